// Experiment 6: the organ statics against CalculiX. Organ-like and anatomical meshes at their native
// resolution (organ_cases.h: the liver scene, SOFA's liver2 and the shared anatomical meshes, each
// with its own clamp, load and material) hang or bend under their own weight; the reference is
// CalculiX C3D10 NLGEOM on TetGen refinements of the same surface until max |u| moves < 0.5 %.
// Beside the meshless CPU reference at the defaults (and the paper's formulation, c = 0): linear
// C3D4 tets and the corotated linear-tet FEM on the native mesh, and a refinement row of the liver.
// Reported: max |u| and the relative L2 error over the native surface vertices every refinement
// keeps, and the inverted render tets at rest.
#include "bench/calculix.h"
#include "bench/organ_cases.h"
#include "bench/report_experiments.h"
#include "bench/report_runs.h"
#include "bench/report_table.h"
#include "mesh/mesh_stats.h"
#include "mesh/remesh.h"
#include "sim/fem/corotated_fem.h"

#include <algorithm>
#include <cmath>
#include <sstream>

namespace mfem::bench::report {
namespace {

struct Row {
  std::string organ, method;
  double stabilization = 0.0, support = 0.0;
  double maxU = 0.0, l2 = NAN, maxUErrorPct = NAN;
  int inverted = 0, substeps = 0;
  double wallS = 0.0;
  bool converged = true;
  std::size_t points = 0;
};

Row scored(const OrganCase& c, const std::string& method, const OrganReference& ref, const std::vector<glm::dvec3>& u) {
  Row r{c.name, method};
  const OrganError e = organError(ref, u);
  r.maxU = e.maxU;
  r.maxUErrorPct = e.maxUErrorPct;
  r.l2 = e.l2;
  r.points = c.mesh.position.size();
  return r;
}

// points > 0: simulated on about that many points (simulation.points), mapped back to the native mesh.
Row meshlessRow(const OrganCase& c, const OrganReference& ref, double stabilization, const std::string& method = "meshless CPU",
                std::size_t points = 0) {
  sim::Settings s = c.settings;
  s.material.stabilization = stabilization;
  const OrganRun run = settleOrgan(c, s, watchedVertex(c, ref), points);
  Row r = scored(c, method, ref, run.displacement);
  r.stabilization = stabilization;
  r.support = s.support;
  r.converged = run.converged;
  r.wallS = run.wallS;
  r.substeps = run.substepsPerFrame;
  r.inverted = int(run.invertedTets);
  return r;
}

constexpr const char* kResampledMethod = "meshless CPU, 2x points (simulation.points)";

Row linearTetRows(const Context& ctx, const OrganCase& c, const OrganReference& ref, std::vector<Row>& rows) {
  const CalculixResult lin = calculixStatic(c.mesh, c.settings, fixedFlags(c.mesh, c.settings), ctx.outdir / "calculix",
                                            slug(c.name) + "_c3d4", Element::C3D4);
  Row r = scored(c, "CalculiX C3D4 (same mesh)", ref, lin.displacement);
  r.wallS = lin.wallS;
  rows.push_back(r);
  fem::CorotatedFem fem(c.mesh, femMaterial(c.settings.material), fixedIndices(fixedFlags(c.mesh, c.settings)),
                        c.settings.gravity);
  const auto t0 = std::chrono::steady_clock::now();
  const fem::StaticResult res = fem.solveStatic();
  std::vector<glm::dvec3> u(c.mesh.position.size()), x(u.size());
  for (std::size_t i = 0; i < u.size(); ++i) {
    u[i] = fem.displacement(i);
    x[i] = fem.position(i);
  }
  Row f = scored(c, "corotated linear-tet FEM", ref, u);
  f.wallS = secondsSince(t0);
  f.converged = res.converged;
  f.inverted = int(mesh::invertedTets(c.mesh.tets, x));
  return f;
}

// The liver simulated on TetGen refinements of its own surface (2x, 4x its points), compared on the
// native surface vertices they keep.
void refinementRows(const Context& ctx, const OrganCase& c, const OrganReference& ref, std::vector<Row>& rows) {
  const mesh::Box b = mesh::boundingBox(c.mesh.position);
  for (const std::size_t factor : {2u, 4u}) {
    OrganCase fine = c;
    fine.mesh = mesh::remesh(c.mesh, factor * c.mesh.position.size(), c.source);
    if (!ref.solved) return;
    const std::vector<std::uint32_t> match = mesh::matchVertices(c.mesh.position, fine.mesh.position, 1e-9 * glm::length(b.max - b.min));
    OrganReference mapped = ref;  // the reference's vertices as the refined mesh numbers them
    for (std::uint32_t& v : mapped.vertex) v = match[v];
    Row r = meshlessRow(fine, mapped, sim::Material{}.stabilization, "meshless CPU, refined");
    r.organ = c.name;
    rows.push_back(r);
    progress(ctx, "exp6 " + c.name + " refined to " + std::to_string(r.points) + " points: " + signedPercent(r.maxUErrorPct));
  }
}

void organRows(const Context& ctx, const OrganCase& c, const OrganReference& ref, std::vector<Row>& rows) {
  if (ref.solved) {
    Row refRow{c.name, "CalculiX C3D10 NLGEOM (" + std::to_string(ref.points.back()) + " points)"};
    refRow.maxU = ref.maxU.back();
    refRow.wallS = ref.wallS;
    refRow.points = ref.points.back();
    rows.push_back(refRow);
    rows.push_back(linearTetRows(ctx, c, ref, rows));
  }
  const double defaults = sim::Material{}.stabilization;
  std::vector<double> cs{0.0, defaults};
  if (!ctx.quick && c.name == "liver scene") cs = {0.0, 0.1, defaults, 0.5, 1.0};
  for (double k : cs) {
    rows.push_back(meshlessRow(c, ref, k));
    progress(ctx, "exp6 " + c.name + " c=" + num(k) + ": " + signedPercent(rows.back().maxUErrorPct) + ", L2 " +
                      num(rows.back().l2, 3) + ", inverted " + std::to_string(rows.back().inverted));
  }
  if (!ctx.quick && c.name == "liver scene") refinementRows(ctx, c, ref, rows);
  if (!ctx.quick) {  // the resolution knob at about twice the native points, mapped back
    Row r = meshlessRow(c, ref, defaults, kResampledMethod, 2 * c.mesh.position.size());
    r.points = c.mesh.position.size();  // the native mesh's count: the spread's size class
    rows.push_back(r);
    progress(ctx, "exp6 " + c.name + " on twice its points: " + signedPercent(r.maxUErrorPct) + ", L2 " + num(r.l2, 3));
  }
}

Table table(const std::vector<Row>& rows) {
  Table t({{"organ"}, {"method"}, {"stabilization", "c", Align::Right}, {"support", "h", Align::Right},
           {"max_u_mm", "max \\|u\\| (mm)", Align::Right}, {"max_u_error_pct", "vs reference", Align::Right},
           {"l2_error", "L2 error", Align::Right}, {"inverted_tets", "inverted tets", Align::Right},
           {"substeps_per_frame", "substeps/frame", Align::Right}, {"wall_s", "wall (s)", Align::Right}, {"converged", ""},
           {"points", "points", Align::Right}});
  for (const Row& r : rows) {
    const bool meshless = r.method.rfind("meshless", 0) == 0;
    t.add({r.organ, r.method, {num(r.stabilization), meshless ? num(r.stabilization) : "-"},
           {num(r.support), meshless ? num(r.support) : "-"},
           {num(1e3 * r.maxU, 6), fixed(1e3 * r.maxU, 2) + (r.converged ? "" : " (not settled)")},
           {num(r.maxUErrorPct, 4), signedPercent(r.maxUErrorPct)},
           {num(r.l2, 4), std::isfinite(r.l2) ? fixed(r.l2, 3) : "-"}, r.inverted,
           {std::to_string(r.substeps), r.substeps ? std::to_string(r.substeps) : "-"}, {num(r.wallS, 3), fixed(r.wallS, 1)},
           r.converged, r.points});
  }
  return t;
}

// "worst -19.0 %, median -6.3 %" of the rows `method` at c (any c when c < 0) over the cases of at
// least kLargeMesh points: the accuracy a user can expect on an unseen mesh.
constexpr std::size_t kLargeMesh = 1000;
std::string spread(const std::vector<Row>& rows, const std::string& method, double c) {
  std::vector<double> err, l2;
  for (const Row& r : rows)
    if (r.method == method && r.points >= kLargeMesh && (c < 0.0 || r.stabilization == c) && std::isfinite(r.maxUErrorPct)) {
      err.push_back(r.maxUErrorPct);
      l2.push_back(r.l2);
    }
  if (err.empty()) return "no case";
  const auto byMagnitude = [](double a, double b) { return std::abs(a) < std::abs(b); };
  std::sort(err.begin(), err.end(), byMagnitude);
  std::sort(l2.begin(), l2.end());
  const auto median = [](const std::vector<double>& v) { return v.size() % 2 ? v[v.size() / 2] : 0.5 * (v[v.size() / 2 - 1] + v[v.size() / 2]); };
  // The median of the magnitudes: of signed values sorted by magnitude, the two middle ones can
  // cancel (-8.2 % and +9.8 % gave "0.8 %").
  std::vector<double> magnitude(err.size());
  std::transform(err.begin(), err.end(), magnitude.begin(), [](double e) { return std::abs(e); });
  return "max |u| worst " + signedPercent(err.back()) + ", median |error| " + fixed(median(magnitude), 1) +
         " %; L2 worst " + fixed(l2.back(), 3) + ", median " + fixed(median(l2), 3) + " (" + std::to_string(err.size()) +
         " meshes)";
}

std::string caseList(const std::vector<OrganCase>& cases, const std::vector<OrganReference>& refs) {
  std::ostringstream md;
  md << "| organ | file | points | load | material | reference refinements (points: max \\|u\\| mm) | last change |\n"
        "|---|---|---:|---|---|---|---:|\n";
  for (std::size_t i = 0; i < cases.size(); ++i) {
    const OrganCase& c = cases[i];
    std::string levels;
    for (std::size_t k = 0; k < refs[i].points.size(); ++k)
      levels += (k ? ", " : "") + std::to_string(refs[i].points[k]) + ": " + fixed(1e3 * refs[i].maxU[k], 3);
    if (refs[i].failedPoints)
      levels += ", " + std::to_string(refs[i].failedPoints) + ": NLGEOM stopped at " + fixed(100 * refs[i].failedLoad, 1) +
                " % of the load";
    md << "| " << c.name << " | `" << c.source << "` | " << c.mesh.position.size() << " | " << c.load << " | "
       << materialText(c.settings.material) << " | " << levels << " | "
       << (refs[i].points.size() > 1 ? fixed(100 * refs[i].change, 2) + " %" : "-") << " |\n";
  }
  return md.str();
}

}  // namespace

std::string organStatics(const Context& ctx) {
  std::ostringstream md;
  md << "## 6. Organ statics against CalculiX\n\n";
  const bool ccx = calculixAvailable();
  if (!ccx) {
    progress(ctx, "exp6: ccx not installed, no reference");
    md << "CalculiX (`ccx`) is not installed here, so the rows have no reference and no linear-tet CalculiX run: "
          "install the Debian package calculix-ccx for the error columns.\n\n";
  }
  std::vector<OrganCase> cases = organCases(ctx);
  std::vector<OrganReference> refs;
  std::vector<Row> rows;
  std::string failed;
  for (auto c = cases.begin(); c != cases.end();) {
    try {  // one case's failed CalculiX solve drops that case, not the experiment
      refs.push_back(organReference(ctx, *c));
    } catch (const std::exception& e) {
      progress(ctx, "exp6 " + c->name + ": no reference: " + e.what());
      failed += "- " + c->name + ": no reference (`" + e.what() + "`), left out.\n";
      c = cases.erase(c);
      continue;
    }
    organRows(ctx, *c, refs.back(), rows);
    ++c;
  }
  if (cases.empty()) throw std::runtime_error("no organ case has a reference");
  if (!failed.empty()) md << failed << "\n";
  const Table t = table(rows);
  t.writeCsv(ctx.outdir / "organ_static.csv");
  const std::string defaults = num(sim::Material{}.stabilization);
  md << "Each mesh at its native resolution, in metres, StVK (CalculiX's material under `*STATIC, NLGEOM`, whatever "
        "model a scene ships), under its own weight (g = " << acceleration(cases.front().settings.gravity) << " for the "
        "liver scene; the others along their stated axis). Reference: CalculiX C3D10 NLGEOM on the native mesh, then on "
        "TetGen refinements of its surface (2x, 4x, ... its points, at most " << kMaxReferencePoints << "; a void the mesh's tets leave stays empty) until max |u| "
        "moves less than " << num(100 * kConvergedChange) << " % (a refinement whose NLGEOM solve ccx cannot finish ends it: the last finished level is the reference)"
     << (ctx.quick ? " (--quick: the native mesh's C3D10 alone)" : "") << "; every error is over the native surface vertices "
        "the refinements keep. Meshless: the CPU reference run to rest (damping 30 1/s) at the defaults (c = " << defaults
     << ", h = 2) and in the paper's formulation (c = 0). Linear tets on the same mesh: CalculiX C3D4 NLGEOM and the "
        "project's corotated FEM.\n\n"
     << (ccx ? caseList(cases, refs) + "\n" : "") << t.markdown() << "\n"
     << "On the meshes of at least " << kLargeMesh << " points:\n"
     << "- meshless, defaults (c = " << defaults << "): " << spread(rows, "meshless CPU", sim::Material{}.stabilization) << ";\n"
     << "- meshless, the paper's formulation (c = 0): " << spread(rows, "meshless CPU", 0.0) << ";\n"
     << "- linear C3D4 tets on the same mesh: " << spread(rows, "CalculiX C3D4 (same mesh)", -1.0)
     << (ctx.quick ? ".\n\n" : ";\n- meshless, defaults, simulated on about twice the native points (`simulation.points`: a "
                                "TetGen mesh of the same surface carries the physics, mapped back to the native vertices): " +
                                    spread(rows, kResampledMethod, -1.0) + ".\n\n")
     << "Data: `organ_static.csv`; CalculiX inputs and outputs: `calculix/`.\n\n";
  return md.str();
}

}  // namespace mfem::bench::report
