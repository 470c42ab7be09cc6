#pragma once
// Shared pieces of `meshless-bench report OUTDIR [--quick]`: the run context, progress lines on
// stderr, the cantilever benchmark cases of shared/data/beam_benchmark/REFERENCE.md, the adapters
// from the meshless settings to the FEM baseline's inputs and number formatting (tables:
// report_table.h). Each experiment (report_<name>.cpp) returns a Markdown section for REPORT.md.
#include "mesh/tet_mesh.h"
#include "sim/core/settings.h"

#include <chrono>
#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

namespace mfem::fem {
struct Material;  // sim/fem/corotated_fem.h: only femMaterial() needs it, so the Eigen headers stay out
}  // namespace mfem::fem

namespace mfem::bench::report {

struct Context {
  std::filesystem::path outdir;  // every CSV / PNG goes here; REPORT.md links them by file name
  bool quick = false;            // CI size: fewer meshes, coarser grids, shorter runs
  std::string command;           // the command line that made the report (printed on every figure)
  std::string machine;           // one line: CPU model, cores, GL renderer or "no GPU"
  std::string stamp;             // the running section's line: command, commit, machine, date (bench_report.cpp)
  std::filesystem::path baseline;  // --baseline: another build's meshless-fem for experiment 8's user timing
  std::chrono::steady_clock::time_point start = std::chrono::steady_clock::now();
};

// "[report 03:12] message" on stderr, flushed (minutes:seconds since ctx.start).
void progress(const Context& ctx, const std::string& message);

std::string num(double v, int digits = 4);   // %.{digits}g, "nan"/"inf" for non-finite values
std::string fixed(double v, int decimals);   // %.{decimals}f
// A bench table's row as it is made: appended to `markdown` and printed on stdout (flushed, so
// that a long run shows its progress).
void echo(std::string& markdown, const std::string& text);
// The comma-separated items of a command-line list ("0,0.3") or a CSV line, as written.
std::vector<std::string> splitCommas(const std::string& text);
// The same items as numbers (std::stod; throws std::invalid_argument on a non-number).
std::vector<double> numberList(const std::string& text);
std::string signedPercent(double pct);       // "+1.2 %", "-0.4 %"; "-" for a non-finite value

// Scene facts in words, so that the prose follows the loaded scene: "30 kPa", "100 MPa", "10 GPa"
// (num() of the value in the largest unit it reaches, Pa below 1 kPa).
std::string modulus(double pa);
// "E = 30 kPa, nu = 0.45, rho = 1060 kg/m^3".
std::string materialText(const sim::Material& m);
// "9.81 m/s^2 along -y" for an axis-aligned vector, "(x, y, z) m/s^2" otherwise.
std::string acceleration(const glm::dvec3& g);
// The points the boxes clamp on `mesh`, by the faces that cut into its bounds: "points with y >= 0.066 m"
// ("x <= 0 m and y >= 1 m" for several faces, boxes joined with " or "); "no points" for no box.
std::string clampedPoints(const std::vector<sim::Box>& boxes, const mesh::TetMesh& mesh);

// Footer lines for a figure: machine, the given settings line, the command.
std::vector<std::string> footer(const Context& ctx, const std::string& settings);

// One cantilever of REFERENCE.md: clamped at x = 0 (.fix0), tip vertex (.tip) at (L, W/2, H/2).
struct Beam {
  std::string name;                   // "b20", "b40", "b80"
  mesh::TetMesh mesh;
  std::vector<std::uint32_t> fixed;   // 0-based vertex indices
  std::uint32_t tip = 0;
  double calculixSagMm = 0.0;         // CalculiX C3D20R linear static tip sag (REFERENCE.md), mm
  double calculixF1Hz = 0.0;          // CalculiX first bending frequency, Hz
  double linearTetSagMm = 0.0;        // REFERENCE.md's corotated linear-tet FEM sag on this mesh, mm
};

inline constexpr double kBeamE = 1e8, kBeamNu = 0.3, kBeamDensity = 1000.0, kBeamGravity = 9.81;
inline constexpr double kBeamLength = 1.0, kBeamHeight = 0.1;
inline constexpr double kEulerBernoulliSagMm = 14.715;  // 3 rho g L^4 / (2 E H^2), REFERENCE.md

// Loads <shared data>/beam_benchmark/<name>.{node,ele,fix0,tip}; the shared data folder is
// mesh::sharedDataDir() ($MFEM_SHARED_DATA or ../shared/data beside the clone). Throws mesh::MeshError (file:line:
// reason) for a bad or missing file and std::invalid_argument for an unknown name.
Beam loadBeam(const std::string& name);

// The beam's material: E, nu, rho as above, no damping, kv = 0, the other fields at their defaults.
sim::Material beamMaterial();
// Meshless settings for the beam: beamMaterial() with `damping` (1/s), gravity -z, fixed vertices by
// index, frame dt 1/60, automatic substeps.
sim::Settings beamSettings(const Beam& beam, sim::Kernel kernel, double support, double damping);
// The static runs' settings (report experiment 1, meshless-bench organs --beams): beamSettings with
// mass-proportional damping c = 2 omega_1, so the first bending mode is critically damped and every
// higher mode decays at c/2; the beam comes to rest in ~0.5 s and the equilibrium is unchanged.
sim::Settings beamSettleSettings(const Beam& beam, sim::Kernel kernel, double support);
// Their rest criterion: tip u_z changes by < kBeamRestTolerance relative in each of 5 frames (1/60 s);
// the residual motion is then ~1e-5 of the sag, far below the percent-level differences measured.
// A run that has not settled after kBeamMaxSettleTime simulated seconds is flagged.
inline constexpr double kBeamRestTolerance = 1e-5, kBeamMaxSettleTime = 3.0;

// The corotated FEM baseline's material for a meshless one: E, nu and density. The damping and the
// meshless-only terms (kv, stabilization, model) are not carried: the FEM baselines run undamped.
fem::Material femMaterial(const sim::Material& material);
// The points `settings` fixes on `mesh` (sim::core::fixedPoints: its boxes in rest coordinates and
// its fixedIndices), #N flags, 1 = fixed. Throws std::invalid_argument as fixedPoints does.
std::vector<std::uint8_t> fixedFlags(const mesh::TetMesh& mesh, const sim::Settings& settings);
// The indices of the set flags, ascending: the fixed vertices fem::CorotatedFem takes.
std::vector<std::uint32_t> fixedIndices(const std::vector<std::uint8_t>& flags);

const char* kernelName(sim::Kernel kernel);  // "normal", "spiky", "blobby"
const char* modelName(sim::MaterialModel model);  // the scene key's spelling (sim::info(model).key)
// Every row of sim::materialModels(), StVK (the default and CalculiX's material) first.
std::vector<sim::MaterialModel> materialModelList();
// The panel labels of every model but StVK, "a, b and c": for the report's prose.
std::string otherModelLabels();

double secondsSince(std::chrono::steady_clock::time_point t0);

}  // namespace mfem::bench::report
