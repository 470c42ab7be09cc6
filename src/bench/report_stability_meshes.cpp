// Experiment 3b: the automatic dt against the largest stable fixed dt on real meshes (the bundled
// liver, spx, the raptor, the PBD armadillo, the b20 / b40 / b80 beams) at their shipped materials
// and at E = 1e4 and 1e8 Pa, nu = 0.3 and 0.49, with no damping.
#include "bench/report_experiments.h"
#include "bench/report_stability_trial.h"

#include "mesh/load_mesh.h"
#include "mesh/shared_data.h"
#include "sim/scene.h"

#include <cmath>
#include <functional>
#include <sstream>

namespace mfem::bench::report {
namespace {

// The swept materials beside each body's own (--quick: kSweptE[1] with kSweptNu[0] only).
constexpr double kSweptE[] = {1e4, 1e8}, kSweptNu[] = {0.3, 0.49};

struct Body {
  std::string name;
  std::function<std::pair<mesh::TetMesh, sim::Settings>()> load;  // throws when a file is missing
};

std::pair<mesh::TetMesh, sim::Settings> fromScene(const std::filesystem::path& scene) {
  const sim::Scene s = sim::loadScene(scene);
  return {mesh::loadMesh(s.mesh), s.settings};
}

std::vector<Body> bodies(const Context& ctx) {
  const std::filesystem::path scenes = std::filesystem::path(MFEM_DATA_DIR) / "scenes";
  std::vector<Body> b = {{"liver (liver.json)", [=] { return fromScene(scenes / "liver.json"); }}};
  const auto beam = [](const std::string& name) {
    return Body{name, [name] {
                  Beam beam = loadBeam(name);
                  return std::pair{beam.mesh, beamSettings(beam, sim::Kernel::Normal, 2.0, 0.0)};
                }};
  };
  b.push_back(beam("b20"));
  if (ctx.quick) return b;
  b.push_back({"spx (spx-drop.json)", [=] { return fromScene(scenes / "spx-drop.json"); }});
  b.push_back({"raptor (raptor.json)", [=] { return fromScene(scenes / "raptor.json"); }});
  b.push_back({"armadillo_4k (default material)", [] {
                 return std::pair{mesh::loadMesh(mesh::sharedDataDir() / "armadillo_pbd" / "armadillo_4k.node"), sim::Settings{}};
               }});
  b.push_back(beam("b40"));
  b.push_back(beam("b80"));
  return b;
}

struct Row {
  std::string body, material;  // material: "shipped" or "swept"
  double E = 0, nu = 0;
  std::size_t points = 0;
  double autoDt = 0, maxDt = 0, geometricDt = 0;
  bool bounded = true;
  int autoSubsteps = 0, trials = 0;
  double seconds = 0;
  double ratio() const { return autoDt / maxDt; }
};

// stability_meshes.csv and the section's table.
Table table(const std::vector<Row>& rows) {
  Table t({{"body"}, {"", "points", Align::Right}, {"material"}, {"E", "E (Pa)", Align::Right}, {"nu", Align::Right},
           {"points", ""}, {"auto_dt", "automatic dt (s)", Align::Right}, {"max_stable_dt", "largest stable dt (s)", Align::Right},
           {"bounded", ""}, {"auto_over_max", "auto / largest", Align::Right}, {"geometric_dt", "geometric dt (s)", Align::Right},
           {"auto_substeps_per_frame", "auto substeps / 1/60 s frame", Align::Right}, {"trials", ""}, {"seconds", ""}});
  for (const Row& r : rows)
    t.add({r.body, {"", std::to_string(r.points)}, r.material, rounded(r.E, 2), r.nu, r.points, rounded(r.autoDt, 3),
           limitCell(r.maxDt, r.bounded, r.autoDt), r.bounded, rounded(r.ratio(), 3), rounded(r.geometricDt, 3),
           r.autoSubsteps, r.trials, r.seconds});
  return t;
}

}  // namespace

std::string stabilityOnMeshes(const Context& ctx) {
  const long steps = ctx.quick ? 300 : 600;
  const int bisections = ctx.quick ? 2 : 4;
  std::vector<Row> rows;
  std::ostringstream skipped;
  for (const Body& body : bodies(ctx)) {
    std::pair<mesh::TetMesh, sim::Settings> loaded;
    try {
      loaded = body.load();
    } catch (const std::exception& e) {
      skipped << "- " << body.name << ": skipped (" << e.what() << ")\n";
      progress(ctx, "exp3b " + body.name + " skipped: " + e.what());
      continue;
    }
    auto [mesh, shipped] = loaded;
    shipped.material.damping = 0.0;
    shipped.gravity = glm::dvec3(0.0);
    shipped.drag = false;  // the elastic estimate alone (a drag spring only adds its stiffness)
    shipped.floor.reset();
    shipped.sphere.reset();
    std::vector<std::pair<std::string, sim::Material>> materials = {{"shipped", shipped.material}};
    for (const double E : kSweptE)
      for (const double nu : kSweptNu) {
        if (ctx.quick && !(E == kSweptE[1] && nu == kSweptNu[0])) continue;
        sim::Material m = shipped.material;
        m.E = E;
        m.nu = nu;
        materials.push_back({"swept", m});
      }
    sim::cpu::CpuSolver solver(mesh, shipped, 0);
    for (const auto& [label, material] : materials) {
      const auto t0 = std::chrono::steady_clock::now();
      sim::Settings s = shipped;
      s.material = material;
      solver.setSettings(s);
      Row r;
      r.body = body.name;
      r.points = solver.pointData().size();
      r.material = label;
      r.E = material.E;
      r.nu = material.nu;
      r.autoDt = solver.stableDt();
      r.autoSubsteps = solver.substepsPerFrame();
      sim::Settings geometric = s;
      geometric.substepRule = sim::SubstepRule::Geometric;
      r.geometricDt = sim::stableDt(geometric, solver.stabilityScale());
      const StableLimit limit = largestStableDt(solver, r.autoDt, 1e9, steps, bisections);
      r.maxDt = limit.dt;
      r.bounded = limit.bounded;
      r.trials = limit.trials;
      r.seconds = secondsSince(t0);
      rows.push_back(r);
      progress(ctx, "exp3b " + r.body + " E " + num(r.E, 2) + " nu " + num(r.nu) + ": auto / largest stable " +
                        num(r.ratio(), 3));
    }
  }
  double lo = INFINITY, hi = 0;
  int outside = 0;
  for (const Row& r : rows) {
    lo = std::min(lo, r.ratio());
    hi = std::max(hi, r.ratio());
    outside += (r.ratio() < 0.5 || r.ratio() > 1.0) ? 1 : 0;
  }
  const Table t = table(rows);
  t.writeCsv(ctx.outdir / "stability_meshes.csv");
  std::ostringstream md;
  md << "### 3b. The automatic dt on real meshes\n\n"
     << "Each body as shipped (its scene's fixed points; no damping, gravity, drag, floor or sphere) at its shipped "
        "material and at E = " << modulus(kSweptE[0]) << " / " << modulus(kSweptE[1]) << " x nu = " << num(kSweptNu[0])
     << " / " << num(kSweptNu[1]) << (ctx.quick ? " (--quick: the last E with the first nu only)" : "") << ". The largest stable fixed dt is found as in the map above "
        "(perturbed rest, at most " << steps << " steps per trial, " << bisections << " bisections, so resolved to a factor "
        "2^(1/" << (1 << bisections) << ")). The geometric column is the fallback rule 0.3 a / c_p.\n\n"
     << "Over the " << rows.size() << " cases the automatic dt is " << num(lo, 3) << " to " << num(hi, 3)
     << " of the largest stable fixed dt (" << outside << " outside [0.5, 1]).\n\n"
     << t.markdown();
  md << "\n" << skipped.str() << (skipped.str().empty() ? "" : "\n") << "Data: `stability_meshes.csv`.\n\n";
  return md.str();
}

}  // namespace mfem::bench::report
