#pragma once
// Shared pieces of `meshless-bench report OUTDIR [--quick]`: the run context, progress lines on
// stderr, CSV files, the cantilever benchmark cases of shared/data/beam_benchmark/REFERENCE.md and
// number formatting. Each experiment (report_<name>.cpp) returns a Markdown section for REPORT.md.
#include "mesh/tet_mesh.h"
#include "sim/settings.h"

#include <chrono>
#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

namespace mfem::bench::report {

struct Context {
  std::filesystem::path outdir;  // every CSV / PNG goes here; REPORT.md links them by file name
  bool quick = false;            // CI size: fewer meshes, coarser grids, shorter runs
  std::string command;           // the command line that made the report (printed on every figure)
  std::string machine;           // one line: CPU model, cores, GL renderer or "no GPU"
  std::chrono::steady_clock::time_point start = std::chrono::steady_clock::now();
};

// "[report 03:12] message" on stderr, flushed (minutes:seconds since ctx.start).
void progress(const Context& ctx, const std::string& message);

// CSV with a header row; values are written as given (use num()). Throws std::runtime_error naming
// the file when it cannot be written or a row's width differs from the header's.
void writeCsv(const std::filesystem::path& file, const std::vector<std::string>& header,
              const std::vector<std::vector<std::string>>& rows);

std::string num(double v, int digits = 4);   // %.{digits}g, "nan"/"inf" for non-finite values
std::string fixed(double v, int decimals);   // %.{decimals}f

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

// Meshless settings for the beam: E, nu, rho as above (unless changed after), gravity -z, fixed
// vertices by index, frame dt 1/60, automatic substeps, kv = 0.
sim::Settings beamSettings(const Beam& beam, sim::Kernel kernel, double support, double damping);

const char* kernelName(sim::Kernel kernel);  // "normal", "spiky", "blobby"
const char* modelName(sim::MaterialModel model);  // the scene key's spelling: "stvk", "neohookean", "corotated"
inline constexpr sim::MaterialModel kMaterialModels[] = {sim::MaterialModel::StVK, sim::MaterialModel::NeoHookean,
                                                         sim::MaterialModel::Corotated};

double secondsSince(std::chrono::steady_clock::time_point t0);

}  // namespace mfem::bench::report
