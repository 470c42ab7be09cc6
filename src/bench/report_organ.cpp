// Experiment 6: the organ statics against CalculiX. The liver scene (data/scenes/liver.json on
// data/liver.tet) and SOFA's coarse liver (shared/data/liver/liver2.msh, clamped the same way) hang
// under their own weight; CalculiX C3D10 NLGEOM (bench/calculix.h) gives the reference field. Every
// meshless formulation (tet stabilisation c, support) is run to rest on the CPU reference, and the
// corotated linear-tet FEM's static solve is shown beside them. Reported: max |u|, the relative L2
// error of the displacement over the vertices and the inverted render tets at rest.
#include "bench/calculix.h"
#include "bench/report_experiments.h"
#include "bench/report_runs.h"
#include "bench/report_table.h"
#include "mesh/load_mesh.h"
#include "mesh/mesh_stats.h"
#include "mesh/shared_data.h"
#include "sim/cpu/cpu_solver.h"
#include "sim/fem/corotated_fem.h"
#include "sim/scene.h"

#include <algorithm>
#include <cmath>
#include <optional>
#include <sstream>

namespace mfem::bench::report {
namespace {

constexpr double kRestTolerance = 1e-5;  // |u| of the watched point, relative, 5 frames in a row
constexpr double kMaxSettleTime = 12.0;  // s simulated
constexpr double kSettleDamping = 30.0;  // 1/s: the liver's first mode (~3 Hz) is about critically damped
constexpr double kSofaClampedHeight = 0.1;  // SOFA's liver: the top tenth of its height is clamped

struct Organ {
  std::string name;
  mesh::TetMesh mesh;
  sim::Settings settings;  // material, gravity and fixed box of the case; damping kSettleDamping, no drag
};

// The liver scene as shipped, and SOFA's liver with the liver scene's material, clamped where its
// top 10 % of height is (as the scene clamps the bundled liver's top).
std::vector<Organ> organs(const Context& ctx) {
  std::vector<Organ> out;
  const sim::Scene scene = sim::loadScene(std::filesystem::path(MFEM_DATA_DIR) / "scenes" / "liver.json");
  Organ liver{"liver scene", mesh::loadMesh(scene.mesh), scene.settings};
  out.push_back(liver);
  if (!ctx.quick) {
    Organ sofa{"SOFA liver2", mesh::loadMesh(mesh::sharedDataDir() / "liver" / "liver2.msh"), scene.settings};
    // SOFA's file has no unit: scale it to the bundled liver's bounding-box diagonal (a real liver's size).
    const mesh::Box l = mesh::boundingBox(liver.mesh.position), b0 = mesh::boundingBox(sofa.mesh.position);
    const double scale = glm::length(l.max - l.min) / glm::length(b0.max - b0.min);
    for (glm::dvec3& p : sofa.mesh.position) p *= scale;
    const mesh::Box b = mesh::boundingBox(sofa.mesh.position);
    sim::Box top;
    top.min = b.min - glm::dvec3(1.0);
    top.max = b.max + glm::dvec3(1.0);
    top.min.y = b.max.y - kSofaClampedHeight * (b.max.y - b.min.y);
    sofa.settings.fixed = {top};
    out.push_back(sofa);
  }
  for (Organ& o : out) {
    o.settings.material.damping = kSettleDamping;
    o.settings.drag = false;
    // CalculiX solves St Venant-Kirchhoff (*ELASTIC under NLGEOM): the meshless runs use the same
    // material, whatever model the scene ships (liver.json ships another), so the error is the
    // discretisation's alone.
    o.settings.material.model = sim::MaterialModel::StVK;
  }
  return out;
}

struct Row {
  std::string organ, method;
  double stabilization = 0.0, support = 0.0;
  double maxU = 0.0, l2 = NAN, maxUErrorPct = NAN;
  int inverted = 0, substeps = 0;
  double wallS = 0.0;
  bool converged = true;
};

std::vector<glm::dvec3> displacements(const std::vector<glm::dvec3>& x, const std::vector<glm::dvec3>& rest) {
  std::vector<glm::dvec3> u(x.size());
  for (std::size_t i = 0; i < x.size(); ++i) u[i] = x[i] - rest[i];
  return u;
}

double maxNorm(const std::vector<glm::dvec3>& u) {
  double m = 0.0;
  for (const auto& v : u) m = std::max(m, glm::length(v));
  return m;
}

// sqrt(sum |u - ref|^2 / sum |ref|^2) over the vertices.
double relativeL2(const std::vector<glm::dvec3>& u, const std::vector<glm::dvec3>& ref) {
  double num = 0.0, den = 0.0;
  for (std::size_t i = 0; i < u.size(); ++i) {
    num += glm::dot(u[i] - ref[i], u[i] - ref[i]);
    den += glm::dot(ref[i], ref[i]);
  }
  return std::sqrt(num / den);
}

void score(Row& r, const std::vector<glm::dvec3>& u, const std::optional<std::vector<glm::dvec3>>& ref) {
  r.maxU = maxNorm(u);
  if (!ref) return;
  r.l2 = relativeL2(u, *ref);
  const double refMax = maxNorm(*ref);
  r.maxUErrorPct = 100.0 * (r.maxU - refMax) / refMax;
}

Row meshlessRow(const Organ& o, double c, double support, const std::optional<std::vector<glm::dvec3>>& ref,
                std::uint32_t watched) {
  sim::Settings s = o.settings;
  s.material.stabilization = c;
  s.support = support;
  sim::cpu::CpuSolver solver(o.mesh, s, 0);
  const glm::dvec3 rest = solver.pointData().restPosition[watched];
  const Settled settled = settleFrames([&] { solver.step(); },
                                       [&] { return glm::dvec3(0.0, 0.0, glm::length(solver.position()[watched] - rest)); },
                                       s.dt, kRestTolerance, kMaxSettleTime);
  Row r{o.name, "meshless CPU", c, support};
  r.converged = settled.converged && settled.finite;
  r.wallS = settled.wallS;
  r.substeps = solver.substepsPerFrame();
  score(r, displacements(solver.position(), solver.pointData().restPosition), ref);
  r.inverted = int(mesh::invertedTets(o.mesh.tets, solver.position()));
  return r;
}

Row femRow(const Organ& o, const std::optional<std::vector<glm::dvec3>>& ref) {
  fem::CorotatedFem fem(o.mesh, femMaterial(o.settings.material), fixedIndices(fixedFlags(o.mesh, o.settings)),
                        o.settings.gravity);
  const auto t0 = std::chrono::steady_clock::now();
  const fem::StaticResult res = fem.solveStatic();
  Row r{o.name, "corotated linear-tet FEM"};
  r.wallS = secondsSince(t0);
  r.converged = res.converged;
  std::vector<glm::dvec3> u(o.mesh.position.size()), x(u.size());
  for (std::size_t i = 0; i < u.size(); ++i) {
    u[i] = fem.displacement(i);
    x[i] = fem.position(i);
  }
  score(r, u, ref);
  r.inverted = int(mesh::invertedTets(o.mesh.tets, x));
  return r;
}

// The CalculiX reference row and field; `watched` gets its most displaced point (the rest rule's).
Row calculixRow(const Context& ctx, const Organ& o, std::optional<std::vector<glm::dvec3>>& ref, std::uint32_t& watched) {
  const std::string job = o.name == "liver scene" ? "liver_scene" : "sofa_liver2";
  const CalculixResult c = calculixStatic(o.mesh, o.settings, fixedFlags(o.mesh, o.settings), ctx.outdir / "calculix", job);
  ref = c.displacement;
  Row r{o.name, "CalculiX C3D10 NLGEOM"};
  r.wallS = c.wallS;
  score(r, c.displacement, ref);
  std::vector<glm::dvec3> x(o.mesh.position.size());
  for (std::size_t i = 0; i < x.size(); ++i) x[i] = o.mesh.position[i] + c.displacement[i];
  r.inverted = int(mesh::invertedTets(o.mesh.tets, x));
  progress(ctx, "exp6 " + o.name + " CalculiX: max|u| " + fixed(1e3 * r.maxU, 3) + " mm, " + fixed(c.wallS, 1) + " s");
  for (std::uint32_t i = 0; i < ref->size(); ++i)
    if (glm::length((*ref)[i]) > glm::length((*ref)[watched])) watched = i;
  return r;
}

// Every formulation of one organ: the reference (when ccx is installed), the FEM, the meshless runs.
void organRows(const Context& ctx, const Organ& o, std::vector<Row>& rows, std::ostringstream& refs) {
  const std::vector<double> stabilizations = ctx.quick ? std::vector<double>{0.0, sim::Material{}.stabilization}
                                                       : std::vector<double>{0.0, 0.1, 0.3, 0.5, 1.0};
  const std::vector<double> supports = ctx.quick ? std::vector<double>{2.0} : std::vector<double>{1.5, 2.0, 3.0};
  std::optional<std::vector<glm::dvec3>> ref;
  std::uint32_t watched = 0;
  if (calculixAvailable()) {
    rows.push_back(calculixRow(ctx, o, ref, watched));
  } else {
    refs << "CalculiX (`ccx`) is not installed here, so the " << o.name
         << " rows have no reference: install the Debian package calculix-ccx for the error columns.\n\n";
    progress(ctx, "exp6 " + o.name + ": ccx not installed, no reference");
    watched = std::uint32_t(std::max_element(o.mesh.position.begin(), o.mesh.position.end(),
                                             [](const auto& a, const auto& b) { return a.y > b.y; }) -
                            o.mesh.position.begin());
  }
  rows.push_back(femRow(o, ref));
  for (double h : supports)
    for (double c : stabilizations) {
      if (std::abs(h - 2.0) > 1e-9 && c != 0.0 && c != sim::Material{}.stabilization) continue;
      rows.push_back(meshlessRow(o, c, h, ref, watched));
      const Row& r = rows.back();
      progress(ctx, "exp6 " + o.name + " c=" + num(c) + " h=" + num(h) + ": max|u| " + fixed(1e3 * r.maxU, 3) +
                        " mm, L2 " + num(r.l2, 3) + ", inverted " + std::to_string(r.inverted));
    }
}

// organ_static.csv and the section's table.
Table table(const std::vector<Row>& rows) {
  Table t({{"organ"}, {"method"}, {"stabilization", "c", Align::Right}, {"support", "h", Align::Right},
           {"max_u_mm", "max \\|u\\| (mm)", Align::Right}, {"max_u_error_pct", "vs CalculiX", Align::Right},
           {"l2_error", "L2 error", Align::Right}, {"inverted_tets", "inverted tets", Align::Right},
           {"substeps_per_frame", "substeps/frame", Align::Right}, {"wall_s", "wall (s)", Align::Right}, {"converged", ""}});
  for (const Row& r : rows) {
    const bool meshless = r.method == "meshless CPU";
    t.add({r.organ, r.method, {num(r.stabilization), meshless ? num(r.stabilization) : "-"},
           {num(r.support), meshless ? num(r.support) : "-"},
           {num(1e3 * r.maxU, 6), fixed(1e3 * r.maxU, 2) + (r.converged ? "" : " (not settled)")},
           {num(r.maxUErrorPct, 4), signedPercent(r.maxUErrorPct)},
           {num(r.l2, 4), std::isfinite(r.l2) ? fixed(r.l2, 3) : "-"}, r.inverted,
           {std::to_string(r.substeps), r.substeps ? std::to_string(r.substeps) : "-"}, {num(r.wallS, 3), fixed(r.wallS, 1)},
           r.converged});
  }
  return t;
}

// The case as `liver` (the scene's own settings) states it.
std::string setup(const Organ& liver) {
  std::ostringstream md;
  md << "The liver scene (`data/scenes/liver.json`: " << materialText(liver.settings.material)
     << ", g = " << acceleration(liver.settings.gravity) << ", "
     << clampedPoints(liver.settings.fixed, liver.mesh) << " clamped)";
  return md.str();
}

}  // namespace

std::string organStatics(const Context& ctx) {
  std::vector<Row> rows;
  std::ostringstream refs;
  const std::vector<Organ> cases = organs(ctx);
  for (const Organ& o : cases) organRows(ctx, o, rows, refs);
  const Table t = table(rows);
  t.writeCsv(ctx.outdir / "organ_static.csv");
  std::ostringstream md;
  md << "## 6. Organ statics against CalculiX\n\n"
     << setup(cases.front()) << " and SOFA's coarse liver (`liver/liver2.msh`, scaled to the bundled liver's bounding-box "
        "diagonal, the same material, its top " << num(100 * kSofaClampedHeight) << " % of height clamped) hang under their own weight. Reference: CalculiX 2.20 `*STATIC, NLGEOM` (St Venant-Kirchhoff, "
        "the meshless runs' material too, whatever model the scene ships) on quadratic tets C3D10 made from the same tets by adding mid-edge nodes. Meshless runs: "
        "the CPU reference with damping " << num(kSettleDamping) << " 1/s run to rest (|u| of the most displaced point "
        "changing by < " << num(kRestTolerance) << " relative over 5 frames), for the tet stabilisation coefficient c "
        "(`material.stabilization`) and support h / mean edge. L2 = sqrt(sum |u - u_ref|^2 / sum |u_ref|^2) over the "
        "vertices; inverted = render tets with negative deformed volume at rest.\n\n" << refs.str()
     << t.markdown() << "\nData: `organ_static.csv`; CalculiX input and output: `calculix/`.\n\n";
  return md.str();
}

}  // namespace mfem::bench::report
