// The organ cases and their refined CalculiX references (organ_cases.h).
#include "bench/organ_cases.h"

#include "bench/calculix.h"
#include "mesh/boundary.h"
#include "mesh/load_mesh.h"
#include "mesh/mesh_stats.h"
#include "mesh/remesh.h"
#include "mesh/shared_data.h"
#include "sim/scene.h"

#include <algorithm>
#include <cmath>
#include <fstream>
#include <sstream>
#include <stdexcept>

namespace mfem::bench::report {
namespace {

constexpr double kSettleDamping = 30.0;  // 1/s: the organs' first modes (~1-5 Hz) about critically damped

// A shared mesh, its size, clamp and load. The axis is the clamp's; the slab is the `fraction` of
// the body's extent along it at the low (atMax false) or high end.
struct SharedCase {
  const char* name;
  const char* file;  // under ../shared/data
  double diagonal;   // m, the size the file's units are scaled to
  int axis;
  bool atMax;
  double fraction;
  glm::dvec3 gravityDirection;
  double E, nu;
};

// Chosen for a sag of a few per cent of each body's size; nu up to 0.49 (nearly incompressible).
// Loads CalculiX's NLGEOM could not finish (increments cut back below 1e-3 of the load): the bunny
// at 30 kPa (stalled at 85 % on its 7,457-point refinement), the tongue cantilevered from its root
// at 5 and 20 kPa, and the PBD armadillo bent sideways over its feet at 10 and 40 kPa. The ossicles
// at 10 kPa solved but sagged 42 % of their size, so they take 200 kPa.
constexpr SharedCase kShared[] = {
    {"SOFA liver2", "liver/liver2.msh", 0.0, 1, true, 0.10, {0, -1, 0}, 3.0e4, 0.45},
    {"bunny", "bunny_sofa/Bunny.vtk", 0.15, 0, false, 0.15, {0, -1, 0}, 1.0e5, 0.30},
    {"armadillo (SOFA)", "armadillo_sofa/Armadillo_Tetra_4406.vtu", 0.20, 1, true, 0.10, {0, -1, 0}, 2.0e4, 0.49},
    {"tongue", "tongue/volumetricTongue.vtu", 0.08, 2, true, 0.20, {0, 0, -1}, 2.0e4, 0.49},
    {"armadillo (PBD)", "armadillo_pbd/armadillo_4k.node", 0.20, 1, false, 0.10, {1, 0, 0}, 2.0e5, 0.45},
    {"ossicles", "ossicles/Ossicles.vtu", 0.10, 1, true, 0.15, {0, -1, 0}, 2.0e5, 0.40},
};

sim::Box slab(const mesh::Box& b, int axis, bool atMax, double fraction) {
  sim::Box s{b.min - glm::dvec3(1.0), b.max + glm::dvec3(1.0)};
  const double extent = b.max[axis] - b.min[axis];
  if (atMax) s.min[axis] = b.max[axis] - fraction * extent;
  else s.max[axis] = b.min[axis] + fraction * extent;
  return s;
}

std::string describe(const SharedCase& c) {
  static const char* axes = "xyz";
  std::ostringstream s;
  // Hanging: gravity along the clamp's axis, away from the clamp.
  const bool hanging = c.gravityDirection[c.axis] == (c.atMax ? -1.0 : 1.0);
  s << (hanging ? "hanging" : "cantilevered") << ", " << (c.atMax ? "top" : "bottom") << " " << num(100 * c.fraction, 2)
    << " % of " << axes[c.axis] << " clamped";
  return s.str();
}

void settle(sim::Settings& s) {
  s.material.damping = kSettleDamping;
  s.drag = false;
  s.material.model = sim::MaterialModel::StVK;  // CalculiX's material under NLGEOM
}

}  // namespace

std::vector<OrganCase> organCases(const Context& ctx) {
  std::vector<OrganCase> out;
  const sim::Scene scene = sim::loadScene(std::filesystem::path(MFEM_DATA_DIR) / "scenes" / "liver.json");
  OrganCase liver{"liver scene", "data/liver.tet", "hanging, the scene's cap clamped", mesh::loadMesh(scene.mesh),
                  scene.settings};
  settle(liver.settings);
  out.push_back(liver);
  if (ctx.quick) return out;
  const mesh::Box lb = mesh::boundingBox(liver.mesh.position);
  for (const SharedCase& c : kShared) {
    const std::filesystem::path file = mesh::sharedDataDir() / c.file;
    if (!std::filesystem::exists(file)) {
      progress(ctx, std::string("organ cases: ") + file.string() + " absent, " + c.name + " skipped");
      continue;
    }
    OrganCase o{c.name, c.file, describe(c), mesh::loadMesh(file), scene.settings};
    const mesh::Box b0 = mesh::boundingBox(o.mesh.position);
    const double diagonal = c.diagonal > 0.0 ? c.diagonal : glm::length(lb.max - lb.min);
    const double scale = diagonal / glm::length(b0.max - b0.min);
    for (glm::dvec3& p : o.mesh.position) p = (p - b0.min) * scale;
    o.settings.material.E = c.E;
    o.settings.material.nu = c.nu;
    o.settings.gravity = glm::length(scene.settings.gravity) * c.gravityDirection;
    o.settings.fixed = {slab(mesh::boundingBox(o.mesh.position), c.axis, c.atMax, c.fraction)};
    settle(o.settings);
    out.push_back(std::move(o));
  }
  return out;
}

std::string slug(const std::string& name) {
  std::string s;
  for (char ch : name)
    if (std::isalnum(static_cast<unsigned char>(ch))) s += char(std::tolower(static_cast<unsigned char>(ch)));
  return s;
}

namespace {

std::string cacheKey(const Context& ctx, const OrganCase& c) {
  std::ostringstream k;
  k.precision(17);
  const sim::Material& m = c.settings.material;
  k << "v4 " << (ctx.quick ? "quick " : "") << kMaxReferencePoints << ' ' << c.mesh.position.size() << ' ' << c.mesh.tets.size() << ' ' << m.E << ' ' << m.nu << ' ' << m.density
    << ' ' << c.settings.gravity.x << ' ' << c.settings.gravity.y << ' ' << c.settings.gravity.z;
  for (const sim::Box& b : c.settings.fixed) k << ' ' << b.min.x << ' ' << b.min.y << ' ' << b.min.z << ' ' << b.max.x << ' ' << b.max.y << ' ' << b.max.z;
  return k.str();
}

std::optional<OrganReference> readCache(const std::filesystem::path& file, const std::string& key) {
  std::ifstream in(file);
  std::string line;
  if (!in || !std::getline(in, line) || line != key) return std::nullopt;
  OrganReference r;
  r.solved = true;
  std::size_t levels = 0, n = 0;
  in >> levels;
  r.points.resize(levels);
  r.maxU.resize(levels);
  for (std::size_t i = 0; i < levels; ++i) in >> r.points[i] >> r.maxU[i];
  in >> r.change >> r.wallS >> r.failedPoints >> r.failedLoad >> n;
  r.vertex.resize(n);
  r.displacement.resize(n);
  for (std::size_t i = 0; i < n; ++i) in >> r.vertex[i] >> r.displacement[i].x >> r.displacement[i].y >> r.displacement[i].z;
  if (!in) return std::nullopt;
  return r;
}

void writeCache(const std::filesystem::path& file, const std::string& key, const OrganReference& r) {
  std::ofstream out(file);
  out.precision(17);
  out << key << '\n' << r.points.size() << '\n';
  for (std::size_t i = 0; i < r.points.size(); ++i) out << r.points[i] << ' ' << r.maxU[i] << '\n';
  out << r.change << ' ' << r.wallS << ' ' << r.failedPoints << ' ' << r.failedLoad << ' ' << r.vertex.size() << '\n';
  for (std::size_t i = 0; i < r.vertex.size(); ++i) {
    const glm::dvec3& u = r.displacement[i];
    out << r.vertex[i] << ' ' << u.x << ' ' << u.y << ' ' << u.z << '\n';
  }
}

// One refinement's solve: the displacement at the native vertices it shares, max |u| over them.
struct Level {
  std::vector<std::uint32_t> vertex;
  std::vector<glm::dvec3> displacement;
  double maxU = 0.0, wallS = 0.0;
  std::size_t points = 0;
};

// The share of the load a stopped NLGEOM solve reached: the total time of the last increment its .sta
// file lists (CalculiX's step runs from 0 to 1), 0 when there is none.
double reachedLoad(const std::filesystem::path& sta) {
  std::ifstream in(sta);
  std::string line;
  double reached = 0.0;
  while (std::getline(in, line)) {
    std::istringstream row(line);
    int step = 0, increment = 0;
    std::string attempt;
    int iterations = 0;
    double total = 0.0;
    if (row >> step >> increment >> attempt >> iterations >> total) reached = total;
  }
  return reached;
}

// What a refinement ccx could not finish leaves: its vertex count and the share of the load it reached.
struct Failure {
  std::size_t points = 0;
  double load = 0.0;
};

Level solveLevel(const Context& ctx, const OrganCase& c, std::size_t target, Failure* failure = nullptr) {
  const mesh::TetMesh fine = target == 0 ? c.mesh : mesh::remesh(c.mesh, target, c.source);
  const std::string job = slug(c.name) + "_" + std::to_string(fine.position.size());
  CalculixResult res;
  try {
    res = calculixStatic(fine, c.settings, fixedFlags(fine, c.settings), ctx.outdir / "calculix", job);
  } catch (const std::runtime_error& e) {
    if (!failure) throw;
    failure->points = fine.position.size();
    failure->load = reachedLoad(ctx.outdir / "calculix" / (job + ".sta"));
    progress(ctx, "exp6 " + c.name + " reference: the refinement to " + std::to_string(failure->points) +
                      " points stopped at " + fixed(100 * failure->load, 1) + " % of the load (" + e.what() + ")");
    return Level{};
  }
  const mesh::Box b = mesh::boundingBox(c.mesh.position);
  const std::vector<std::uint32_t> match = mesh::matchVertices(c.mesh.position, fine.position, 1e-9 * glm::length(b.max - b.min));
  // Every level is compared on the native surface vertices (the ones every refinement keeps).
  const std::vector<std::uint8_t> surface = mesh::boundaryVertices(mesh::boundaryFaces(c.mesh), c.mesh.position.size());
  Level l;
  l.points = fine.position.size();
  l.wallS = res.wallS;
  for (std::uint32_t i = 0; i < match.size(); ++i) {
    if (match[i] == mesh::kNoVertex || !surface[i]) continue;
    l.vertex.push_back(i);
    l.displacement.push_back(res.displacement[match[i]]);
    l.maxU = std::max(l.maxU, glm::length(res.displacement[match[i]]));
  }
  progress(ctx, "exp6 " + c.name + " reference: " + std::to_string(l.points) + " points, max|u| " +
                    fixed(1e3 * l.maxU, 4) + " mm at " + std::to_string(l.vertex.size()) + " shared vertices, " +
                    fixed(l.wallS, 1) + " s");
  return l;
}

}  // namespace

OrganReference organReference(const Context& ctx, const OrganCase& c) {
  if (!calculixAvailable()) {
    OrganReference r;
    const std::vector<std::uint8_t> surface = mesh::boundaryVertices(mesh::boundaryFaces(c.mesh), c.mesh.position.size());
    for (std::uint32_t i = 0; i < surface.size(); ++i)
      if (surface[i]) r.vertex.push_back(i);
    return r;
  }
  std::filesystem::create_directories(ctx.outdir / "calculix");
  const std::filesystem::path cache = ctx.outdir / "calculix" / (slug(c.name) + ".ref");
  const std::string key = cacheKey(ctx, c);
  if (std::optional<OrganReference> r = readCache(cache, key)) return *r;
  OrganReference r;
  r.solved = true;
  // The native mesh's own C3D10 first (target 0), then refinements of 2x, 4x, ... its vertices.
  std::size_t target = 0;
  Level last = solveLevel(ctx, c, target);
  r.points.push_back(last.points);
  r.maxU.push_back(last.maxU);
  r.wallS = last.wallS;
  r.change = 1.0;
  // --quick (CI): the native mesh's C3D10 alone (for the liver close to its refinements: report section 6).
  // Each refinement asks for twice the points the last one had (TetGen's quality bound may give a
  // coarse surface's first refinement far more than asked). One that ccx cannot finish ends it.
  while (!ctx.quick && 2 * last.points <= kMaxReferencePoints) {
    target = 2 * last.points;
    Failure failure;
    Level next = solveLevel(ctx, c, target, &failure);
    if (failure.points) {
      r.failedPoints = failure.points;
      r.failedLoad = failure.load;
      break;
    }
    r.points.push_back(next.points);
    r.maxU.push_back(next.maxU);
    r.wallS += next.wallS;
    r.change = std::abs(next.maxU - last.maxU) / next.maxU;
    last = std::move(next);
    if (r.change < kConvergedChange) break;
  }
  // A native mesh above half the cap cannot be refined here: its convergence is checked from below,
  // against a TetGen mesh of its surface with half its points (the reference stays the native solve).
  if (!ctx.quick && r.points.size() == 1 && 2 * last.points > kMaxReferencePoints) {
    const Level coarse = solveLevel(ctx, c, last.points / 2);
    r.points.insert(r.points.begin(), coarse.points);
    r.maxU.insert(r.maxU.begin(), coarse.maxU);
    r.wallS += coarse.wallS;
    r.change = std::abs(last.maxU - coarse.maxU) / last.maxU;
  }
  r.vertex = last.vertex;
  r.displacement = last.displacement;
  writeCache(cache, key, r);
  return r;
}

OrganError organError(const OrganReference& ref, const std::vector<glm::dvec3>& u) {
  OrganError e;
  if (!ref.solved) {
    for (const std::uint32_t v : ref.vertex) e.maxU = std::max(e.maxU, glm::length(u[v]));
    e.maxUErrorPct = e.l2 = NAN;
    return e;
  }
  double num = 0.0, den = 0.0, refMax = 0.0;
  for (std::size_t k = 0; k < ref.vertex.size(); ++k) {
    const glm::dvec3& v = u[ref.vertex[k]];
    const glm::dvec3& r = ref.displacement[k];
    e.maxU = std::max(e.maxU, glm::length(v));
    refMax = std::max(refMax, glm::length(r));
    num += glm::dot(v - r, v - r);
    den += glm::dot(r, r);
  }
  e.maxUErrorPct = 100.0 * (e.maxU - refMax) / refMax;
  e.l2 = std::sqrt(num / den);
  return e;
}

}  // namespace mfem::bench::report

#include "app/simulation.h"
#include "bench/report_runs.h"
#include "mesh/resample.h"
#include "mesh/vertex_map.h"
#include "sim/cpu/cpu_solver.h"

namespace mfem::bench::report {

std::uint32_t watchedVertex(const OrganCase& c, const OrganReference& ref) {
  if (!ref.solved) {
    const std::vector<std::uint8_t> fixed = fixedFlags(c.mesh, c.settings);
    glm::dvec3 centre(0.0);
    double n = 0.0;
    for (std::size_t i = 0; i < fixed.size(); ++i)
      if (fixed[i]) centre += c.mesh.position[i], n += 1.0;
    centre /= std::max(n, 1.0);
    const auto far = [&](std::uint32_t a, std::uint32_t b) {
      return glm::length(c.mesh.position[a] - centre) < glm::length(c.mesh.position[b] - centre);
    };
    return *std::max_element(ref.vertex.begin(), ref.vertex.end(), far);
  }
  std::size_t best = 0;
  for (std::size_t k = 0; k < ref.vertex.size(); ++k)
    if (glm::length(ref.displacement[k]) > glm::length(ref.displacement[best])) best = k;
  return ref.vertex.empty() ? 0 : ref.vertex[best];
}

OrganRun settleOrgan(const OrganCase& c, const sim::Settings& s, std::uint32_t watched, std::size_t simulationPoints) {
  constexpr double kRestTolerance = 1e-5, kMaxSettleTime = 12.0;
  const mesh::TetMesh simulation = simulationPoints > 0 ? mesh::resampleBody(c.mesh, simulationPoints, c.source) : c.mesh;
  const mesh::VertexMap map = mesh::mapVertices(simulation, c.mesh);
  const double scale = simulationPoints > 0 ? app::simulationStabilizationScale(c.mesh, simulation) : 1.0;
  sim::cpu::CpuSolver solver(simulation, s, 0, false, scale);
  const glm::dvec3 rest = c.mesh.position[watched];
  const auto watchedU = [&] { return glm::length(mesh::mappedPosition(map, solver.position(), watched) - rest); };
  const Settled settled = settleFrames([&] { solver.step(); }, [&] { return glm::dvec3(0.0, 0.0, watchedU()); },
                                       s.dt, kRestTolerance, kMaxSettleTime);
  OrganRun r;
  r.converged = settled.converged && settled.finite;
  r.wallS = settled.wallS;
  r.points = simulation.position.size();
  r.substepsPerFrame = solver.substepsPerFrame();
  const std::vector<glm::dvec3> x = mesh::mapPositions(map, solver.position());
  r.displacement.resize(c.mesh.position.size());
  for (std::size_t i = 0; i < r.displacement.size(); ++i) r.displacement[i] = x[i] - c.mesh.position[i];
  r.invertedTets = mesh::invertedTets(c.mesh.tets, x);
  return r;
}

}  // namespace mfem::bench::report
