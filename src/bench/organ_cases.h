#pragma once
// The organ experiment's cases (report experiment 6): organ-like and anatomical meshes at their
// native resolution, each in metres with its own clamp, load and material, and a reference
// displacement from CalculiX C3D10 NLGEOM on a TetGen refinement of the same surface, refined
// until its max |u| moves less than kConvergedChange.
#include "bench/report_common.h"
#include "mesh/tet_mesh.h"
#include "sim/core/settings.h"

#include <optional>
#include <string>
#include <vector>

namespace mfem::bench::report {

struct OrganCase {
  std::string name;        // table label
  std::string source;      // the file, for the report: "data/liver.tet", "liver/liver2.msh", ...
  std::string load;        // "hanging" or "cantilevered", and the clamp, in words
  mesh::TetMesh mesh;      // m
  sim::Settings settings;  // StVK (CalculiX's material), the case's E, nu, clamp and gravity; no drag
};

// Every case whose file is present (the shared ones are skipped with a progress line when
// ../shared/data is absent); quick: the shipped liver only.
std::vector<OrganCase> organCases(const Context& ctx);
// A case's name as a CalculiX job stem: its letters and digits, lower case ("SOFA liver2" -> "sofaliver2").
std::string slug(const std::string& name);

inline constexpr double kConvergedChange = 0.005;  // max |u| change between two refinements

struct OrganReference {
  bool solved = false;                        // false: no ccx; vertex = the native surface, no displacement
  std::vector<std::uint32_t> vertex;          // native vertices the refined meshes share, ascending
  std::vector<glm::dvec3> displacement;       // the finest solve's at those vertices, m
  std::vector<std::size_t> points;            // vertices of each refinement solved
  std::vector<double> maxU;                   // its max |u| over the shared vertices, m
  double change = 0.0;                        // |last - previous| / last of maxU
  double wallS = 0.0;                         // ccx time, all refinements
  std::size_t failedPoints = 0;               // the refinement ccx could not finish (0: none), not in points
  double failedLoad = 0.0;                    // the share of the load it reached before it stopped
};

// Solves c's own mesh, then refinements of its surface (mesh::remesh) to 2x, 4x, ... its vertex
// count (at most kMaxReferencePoints) with CalculiX until max |u| changes less than
// kConvergedChange between the last two; cached in ctx.outdir/calculix/<case>.ref (keyed by the case's settings,
// vertex count and kMaxReferencePoints). A refinement whose NLGEOM solve ccx cannot finish (its increments
// cut back below the minimum) ends the refinement: the reference stays the last finished level, and
// failedPoints / failedLoad say where it stopped. ctx.quick: the native mesh's solve alone. Without ccx:
// solved = false.
// ccx here: up to ~25 min and 2 GB per solve at this size (25,887 points: over 10 min and 3.5 GB
// before its first increment).
inline constexpr std::size_t kMaxReferencePoints = 24000;
OrganReference organReference(const Context& ctx, const OrganCase& c);

// Max |u| and sqrt(sum |u - ref|^2 / sum |ref|^2) over the reference's vertices; u: #native. The
// errors are NaN for an unsolved reference.
struct OrganError {
  double maxU = 0.0, maxUErrorPct = 0.0, l2 = 0.0;
};
OrganError organError(const OrganReference& ref, const std::vector<glm::dvec3>& u);

}  // namespace mfem::bench::report

namespace mfem::bench::report {

// The meshless CPU reference run to rest under c's settings with `settings` overriding them (both
// threads): frame by frame until |u| of the reference's most displaced vertex (or, without one, the
// point farthest from the clamp) changes by < 1e-5 relative over 5 frames, at most 12 s simulated.
struct OrganRun {
  std::vector<glm::dvec3> displacement;  // #native, m (mapped from the simulation points when resampled)
  std::size_t points = 0;                // simulation points
  bool converged = false;
  double wallS = 0.0;
  int substepsPerFrame = 0;
  std::size_t invertedTets = 0;
};
// simulationPoints > 0: simulated on mesh::resampleBody(c.mesh, simulationPoints) and mapped back to
// the native vertices (mesh::VertexMap), as the viewer's scene key simulation.points does.
OrganRun settleOrgan(const OrganCase& c, const sim::Settings& settings, std::uint32_t watched,
                     std::size_t simulationPoints = 0);
// The native vertex a run watches: the reference's most displaced one (unsolved: the surface vertex
// farthest from the clamped points' centroid).
std::uint32_t watchedVertex(const OrganCase& c, const OrganReference& ref);

}  // namespace mfem::bench::report
