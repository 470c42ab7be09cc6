// Experiment 3: stability map over E x nu on the small beam (b20): the largest stable fixed dt of
// the explicit meshless step (bisection on dt), beside the automatic substep rule's dt (spectral,
// and the geometric C a / c_p for comparison) and their ratio; whether automatic substepping at a
// 1/60 s frame stays stable and what it costs; the same frame step for the implicit FEM. Then the
// same check on the real meshes (report_stability_meshes.cpp).
#include "bench/report_experiments.h"
#include "bench/report_plot.h"
#include "bench/report_runs.h"
#include "bench/report_stability_trial.h"

#include <algorithm>
#include <cmath>
#include <map>
#include <sstream>

namespace mfem::bench::report {
namespace {

constexpr double kFrameDt = 1.0 / 60.0;

struct Limits {
  double duration;     // s simulated
  long maxSteps;       // whichever comes first: the automatic-substep check
  long maxTrialSteps;  // the same for each bisection trial (a perturbed run above the limit blows up far sooner)
  int bisections;      // after the bracket is found
};

Limits limits(const Context& ctx) {
  return ctx.quick ? Limits{0.25, 5000, 1000, 3} : Limits{1.0, 100000, 4000, 5};
}

struct MapCell {
  sim::MaterialModel model = sim::MaterialModel::StVK;
  bool withFem = true;  // the FEM columns do not depend on the meshless model: run once, with StVK's cells
  double E = 0, nu = 0, autoDt = 0, autoMinDt = 0, geometricDt = 0, maxDt = 0;
  bool bounded = true;
  int autoSubsteps = 0;
  bool autoStable = false;
  double autoMsPerFrame = 0;
  bool femEulerStable = false, femNewmarkStable = false;
  double femEulerMs = 0, femNewmarkMs = 0;
  double ratio() const { return autoDt / maxDt; }  // both near rest, without gravity
};

bool femStable(const Beam& beam, const sim::Material& material, fem::Integrator integrator, const Limits& lim,
               double& msPerStep) {
  fem::CorotatedFem fem(beam.mesh, femMaterial(material), beam.fixed, {0.0, 0.0, -kBeamGravity});
  const double h0 = fem.kineticEnergy() + fem.elasticEnergy() + fem.gravityPotential();
  double scale = 0.0;
  const long n = std::lround(lim.duration / kFrameDt);
  double wall = 0.0;
  bool ok = true;
  for (long s = 0; s < n && ok; ++s) {
    fem.step(kFrameDt, integrator);
    wall += fem.counters().lastStepMs;
    const double ke = fem.kineticEnergy(), el = fem.elasticEnergy(), h = ke + el + fem.gravityPotential();
    scale = std::max(scale, ke + el);
    // Implicit steps dissipate (backward Euler) or conserve (Newmark) energy: growth is instability.
    ok = std::isfinite(h) && h - h0 <= kEnergyDriftFraction * scale + 1e-12;
  }
  msPerStep = wall / double(n);
  return ok;
}

MapCell runCell(const Beam& beam, double E, double nu, const Limits& lim, sim::MaterialModel model) {
  sim::Settings s = beamSettings(beam, sim::Kernel::Normal, 2.0, 0.0);
  s.material.E = E;
  s.material.nu = nu;
  s.material.model = model;
  // The limit itself is measured without gravity: a soft beam collapsing under its weight is a
  // large-deformation run, not a stability limit (and a long fixed step over a short trial can pass
  // through the collapse). The automatic run below has gravity on.
  sim::Settings weightless = s;
  weightless.gravity = glm::dvec3(0.0);
  sim::cpu::CpuSolver solver(beam.mesh, weightless, 0);
  MapCell c;
  c.model = model;
  c.withFem = model == sim::MaterialModel::StVK;
  c.E = E;
  c.nu = nu;
  c.autoDt = solver.stableDt();  // at rest: the solver's own rule
  sim::Settings geometric = s;
  geometric.substepRule = sim::SubstepRule::Geometric;
  c.geometricDt = sim::stableDt(geometric, solver.stabilityScale());
  // A fixed number of steps per trial: the limit is a property of the step, and a long step over a
  // short simulated time would pass in a handful of steps.
  const StableLimit limit = largestStableDt(solver, c.autoDt, INFINITY, lim.maxTrialSteps, lim.bisections);
  c.maxDt = limit.dt;
  c.bounded = limit.bounded;
  // Automatic substepping as the viewer runs it (the count follows the state), from the same start,
  // with gravity.
  solver.setSettings(s);
  const auto t0 = std::chrono::steady_clock::now();
  const AutomaticRun automatic = runAutomatic(solver, lim.duration, lim.maxSteps);
  c.autoStable = automatic.stable;
  c.autoMinDt = automatic.minStableDt;
  c.autoSubsteps = automatic.maxSubsteps;
  c.autoMsPerFrame = 1e3 * secondsSince(t0) / double(std::max(automatic.steps, 1L)) * c.autoSubsteps;
  if (!c.withFem) return c;
  c.femEulerStable = femStable(beam, s.material, fem::Integrator::BackwardEuler, lim, c.femEulerMs);
  c.femNewmarkStable = femStable(beam, s.material, fem::Integrator::Newmark, lim, c.femNewmarkMs);
  return c;
}

// The full grid for StVK (the default); the other models on a reduced grid (every other decade of E,
// nu = 0.3 and 0.499; --quick: two cells), which is what the report's time budget allows.
std::vector<double> youngsModuli(const Context& ctx, sim::MaterialModel model) {
  const bool reduced = model != sim::MaterialModel::StVK;
  if (ctx.quick) return reduced ? std::vector<double>{1e2, 1e10} : std::vector<double>{1e2, 1e6, 1e10};
  if (reduced) return {1e2, 1e4, 1e6, 1e8, 1e10};
  std::vector<double> e;
  for (int k = 2; k <= 10; ++k) e.push_back(std::pow(10.0, k));
  return e;
}

std::vector<double> poissonRatios(const Context& ctx, sim::MaterialModel model) {
  if (model != sim::MaterialModel::StVK) return ctx.quick ? std::vector<double>{0.3} : std::vector<double>{0.3, 0.499};
  if (ctx.quick) return {0.3, 0.499};
  return {0.0, 0.3, 0.45, 0.49, 0.499};
}

void plotMap(const Context& ctx, const std::vector<MapCell>& cells) {
  Plot p;
  p.title = "Exp. 3: largest stable fixed dt of the explicit meshless step (b20 beam)";
  p.xLabel = "Young's modulus E (Pa)";
  p.yLabel = "dt (s)";
  std::map<std::string, Series> measured;
  std::map<double, Series> automatic, geometric;
  for (const auto& c : cells) {
    const std::string model = c.model == sim::MaterialModel::StVK ? "" : std::string(", ") + modelName(c.model);
    auto& m = measured[(model.empty() ? "0" : "1") + model + num(c.nu)];
    m.label = "measured, nu = " + num(c.nu) + model;
    m.dashed = !model.empty();
    m.x.push_back(c.E);
    m.y.push_back(c.maxDt);
  }
  // The rules' dt as dashed lines, for the smallest and largest nu only (the plot stays readable).
  const auto addRule = [](Series& s, const std::string& label, double E, double dt) {
    s.label = label;
    s.dashed = true;
    s.markers = false;
    s.x.push_back(E);
    s.y.push_back(dt);
  };
  double lastStvkNu = cells.front().nu;
  for (const auto& c : cells)
    if (c.model == sim::MaterialModel::StVK) lastStvkNu = c.nu;
  for (const auto& c : cells)
    if (c.model == sim::MaterialModel::StVK && (c.nu == cells.front().nu || c.nu == lastStvkNu)) {
      addRule(automatic[c.nu], "automatic (spectral), nu = " + num(c.nu), c.E, c.autoDt);
      addRule(geometric[c.nu], "geometric 0.3 a / c_p, nu = " + num(c.nu), c.E, c.geometricDt);
    }
  for (const auto& [key, s] : measured) p.series.push_back(s);
  for (const auto* series : {&automatic, &geometric})
    for (const auto& [nu, s] : *series) p.series.push_back(s);
  p.footer = footer(ctx, "b20, normal kernel, h = 2, no damping, perturbed rest; stable = finite and |H - H0| <= 0.5 "
                         "max(KE + U_el); trials " + num(double(limits(ctx).maxTrialSteps)) + " steps without gravity");
  writePlot(ctx.outdir / "stability_dt.png", p);
}

// stability_map.csv and the section's table. "-": the FEM columns of the other models' cells (not
// run; a dash, not an empty cell, because CMake's lists in check_report.cmake drop empty cells).
Table table(const std::vector<MapCell>& cells) {
  Table t({{"", "model"}, {"E", "E (Pa)", Align::Right}, {"nu", Align::Right},
           {"auto_dt_at_rest", "automatic dt at rest (s)", Align::Right}, {"auto_dt_min", "smallest automatic dt (s)", Align::Right},
           {"max_stable_dt", "largest stable dt (s)", Align::Right}, {"bounded", ""},
           {"auto_over_max", "auto / largest", Align::Right}, {"geometric_dt", "geometric dt (s)", Align::Right},
           {"auto_substeps", "most auto substeps / frame", Align::Right}, {"auto_stable", "auto stable"},
           {"meshless_ms_per_frame", "meshless ms / frame", Align::Right}, {"fem_be_stable", "FEM BE 1/60 stable"},
           {"fem_be_ms_per_frame", "FEM BE ms / frame", Align::Right}, {"fem_newmark_stable", "FEM Newmark 1/60 stable"},
           {"fem_newmark_ms_per_frame", "FEM Newmark ms / frame", Align::Right}, {"model", ""}});
  const auto femFlag = [](const MapCell& c, bool stable) { return c.withFem ? flagCell(stable) : Cell("-"); };
  const auto femMs = [](const MapCell& c, double v) { return c.withFem ? rounded(v, 3) : Cell("-"); };
  for (const auto& c : cells)
    t.add({{"", modelName(c.model)}, rounded(c.E, 2), c.nu, rounded(c.autoDt, 3),
           rounded(c.autoMinDt, 3), limitCell(c.maxDt, c.bounded, c.autoDt), c.bounded,
           rounded(c.ratio(), 3), rounded(c.geometricDt, 3), c.autoSubsteps,
           flagCell(c.autoStable), rounded(c.autoMsPerFrame, 3), femFlag(c, c.femEulerStable),
           femMs(c, c.femEulerMs), femFlag(c, c.femNewmarkStable), femMs(c, c.femNewmarkMs), modelName(c.model)});
  return t;
}

// The finding sentence, from the cells: the range of auto / largest and how many fall outside [0.5, 1].
std::string ratioFinding(const std::vector<MapCell>& all, sim::MaterialModel model) {
  std::vector<MapCell> cells;
  for (const auto& c : all)
    if (c.model == model) cells.push_back(c);
  if (cells.empty()) return "";
  double lo = INFINITY, hi = 0;
  int outside = 0, unstable = 0;
  for (const auto& c : cells) {
    lo = std::min(lo, c.ratio());
    hi = std::max(hi, c.ratio());
    outside += (c.ratio() < 0.5 || c.ratio() > 1.0) ? 1 : 0;
    unstable += c.autoStable ? 0 : 1;
  }
  std::ostringstream s;
  s << modelName(model) << ": over the " << cells.size() << " cells the automatic dt is " << num(lo, 3) << " to "
    << num(hi, 3) << " of the largest stable fixed dt (" << outside << " outside [0.5, 1]); automatic substepping was "
    << (unstable ? "**unstable in " + std::to_string(unstable) + " cells**" : "stable in every cell") << ".";
  return s.str();
}

}  // namespace

std::string stabilityMap(const Context& ctx) {
  const Beam beam = loadBeam("b20");
  const Limits lim = limits(ctx);
  std::vector<MapCell> cells;
  // The other models' reduced grids first, then StVK's full map (the table and CSV list StVK first).
  std::vector<sim::MaterialModel> order = materialModelList();
  std::rotate(order.begin(), order.begin() + 1, order.end());  // StVK last
  for (sim::MaterialModel model : order)
  for (double nu : poissonRatios(ctx, model))
    for (double E : youngsModuli(ctx, model)) {
      cells.push_back(runCell(beam, E, nu, lim, model));
      const MapCell& c = cells.back();
      progress(ctx, "exp3 " + std::string(modelName(model)) + " E=" + num(E, 2) + " nu=" + num(nu) + ": auto / largest stable dt " + num(c.ratio(), 3) + ", auto " +
                        std::to_string(c.autoSubsteps) + " substeps " + (c.autoStable ? "stable" : "UNSTABLE"));
    }
  std::stable_partition(cells.begin(), cells.end(), [](const MapCell& c) { return c.model == sim::MaterialModel::StVK; });
  const Table map = table(cells);
  map.writeCsv(ctx.outdir / "stability_map.csv");
  plotMap(ctx, cells);
  std::ostringstream md;
  md << "## 3. Stability map\n\n"
     << "Small beam b20 (" << beam.mesh.position.size() << " points), normal kernel, h = 2 x mean edge, no damping. Every trial starts "
        "from rest plus a pseudo-random displacement of " << num(kPerturbation) << " mean edges on every free point (so "
        "every mode, the highest included, carries energy from the start). A run is stable when every position stays "
        "finite and the total energy H = KE + U_el + U_grav drifts by at most " << num(kEnergyDriftFraction)
     << " of the largest KE + U_el seen (checked every " << kEnergyCheckEvery << " steps), over " << num(lim.duration)
     << " s simulated or " << lim.maxSteps << " steps, whichever comes first, for the automatic run; each bisection "
        "trial runs " << lim.maxTrialSteps << " steps. The largest stable fixed dt is bracketed by doubling or halving from the "
        "automatic dt, then " << lim.bisections << " geometric bisections (so it is resolved to a factor 2^(1/"
     << (1 << lim.bisections) << ")). The bisection trials run without gravity (the rule's limit, near rest); the "
        "automatic run is the viewer's automatic substepping with gravity from the same start (the count follows the "
        "state's stretch frame by frame, so a soft beam collapsing under its weight takes more substeps as it goes; "
        "'smallest automatic dt' is the rule's tightest dt in it). 'automatic' is the solver's rule: " << num(sim::Settings{}.spectralSafety)
     << " x 2 / omega_max, omega_max^2 the largest eigenvalue of M^-1 K at rest (Lanczos, " << sim::core::kLanczosSteps
     << " steps); the geometric column is the fallback rule (substepRule geometric) 0.3 a / c_p (a = smallest neighbour spacing). The FEM columns "
        "run the implicit corotated FEM at dt = 1/60 for the same time; its ms / frame is one step. Meshless ms / frame "
        "is measured with both threads; anything above 16.7 ms is not interactive on this machine.\n\n"
     << "Every material model (`material.model`): StVK (the default) on the full grid; " << otherModelLabels() << " on a reduced "
        "grid (" << youngsModuli(ctx, materialModelList().back()).size() << " values of E x "
     << poissonRatios(ctx, materialModelList().back()).size() << " of nu) for the report's time budget, without the FEM "
        "columns (the FEM does not depend on the meshless model). All share the rest tangent, so near rest they share "
        "omega_max and the automatic dt.\n\n";
  for (sim::MaterialModel model : materialModelList()) md << "- " << ratioFinding(cells, model) << "\n";
  md << "\n"
     << map.markdown() << "\n![stability](stability_dt.png)\n\nData: `stability_map.csv`.\n\n"
     << stabilityOnMeshes(ctx);
  return md.str();
}

}  // namespace mfem::bench::report
