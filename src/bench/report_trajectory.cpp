// Experiment 2: error against run time. Tip trajectory over 1 s from rest under gravity (undamped),
// relative RMS error of tip u_z against a continuum reference and against the same-mesh FEM
// Newmark dt = 1e-4 run (REFERENCE.md's measure), versus wall time per simulated second.
#include "bench/report_experiments.h"
#include "bench/report_plot.h"
#include "bench/report_runs.h"

#include <algorithm>
#include <cmath>
#include <map>
#include <memory>
#include <sstream>

namespace mfem::bench::report {
namespace {

constexpr double kDuration = 1.0;      // s simulated, as REFERENCE.md's table
constexpr double kSampleEvery = 1e-3;  // s between trajectory samples (every step when dt is larger)
constexpr double kReferenceDt = 1e-4;  // REFERENCE.md: Newmark dt = 1e-4 is the reference
// Continuum reference: CalculiX's finest-grid sag and first frequency (80x8x8 bricks).
constexpr double kContinuumSagM = 14.729e-3, kContinuumF1Hz = 5.0923;

struct Case {
  std::string method, mesh, label;  // label: the file stem
  double dt = 0, cfl = 0;           // cfl: meshless safety factor C (dt = C a / c_p), 0 for FEM
  Run run;
  double errContinuum = 0, errSameMesh = 0, f1Hz = 0;
};

fem::Material femMaterial() {
  fem::Material m;
  m.youngModulus = kBeamE;
  m.poissonRatio = kBeamNu;
  m.density = kBeamDensity;
  return m;
}

Run femRun(const Beam& beam, fem::Integrator integrator, double dt) {
  fem::CorotatedFem fem(beam.mesh, femMaterial(), beam.fixed, {0.0, 0.0, -kBeamGravity});
  return runFem(fem, beam.tip, integrator, dt, kDuration, kSampleEvery);
}

Run meshlessRun(const Beam& beam, double cfl, double& dt) {
  sim::Settings s = beamSettings(beam, sim::Kernel::Normal, 2.0, 0.0);
  s.cflSafety = cfl;
  sim::cpu::CpuSolver solver(beam.mesh, s, 0);
  dt = solver.stableDt();
  return runMeshless(solver, beam.tip, dt, kDuration, kSampleEvery);
}

std::string dtName(double dt) {
  if (std::abs(dt - 1.0 / 60.0) < 1e-12) return "1/60";
  if (std::abs(dt - 1.0 / 240.0) < 1e-12) return "1/240";
  return num(dt, 3);
}

struct Plan {
  std::vector<std::string> meshes;                    // FEM meshes
  std::map<std::string, std::vector<double>> cfl;     // meshless C per mesh
  std::map<std::string, std::vector<double>> newmark, euler;  // FEM dt per mesh (reference excluded)
};

Plan plan(const Context& ctx) {
  if (ctx.quick)
    return {{"b20"}, {{"b20", {0.3, 0.15}}}, {{"b20", {1e-3, 1.0 / 60}}}, {{"b20", {1e-3, 1.0 / 60}}}};
  const std::vector<double> dts = {1e-4, 1e-3, 1.0 / 240, 1.0 / 60};
  return {{"b20", "b40", "b80"},
          {{"b20", {0.6, 0.3, 0.15, 0.075}}, {"b40", {0.3, 0.15}}},
          {{"b20", {1e-3, 1.0 / 240, 1.0 / 60}}, {"b40", {1e-3, 1.0 / 240, 1.0 / 60}}, {"b80", {1.0 / 240, 1.0 / 60}}},
          {{"b20", dts}, {"b40", dts}, {"b80", {1.0 / 60}}}};
}

std::vector<Case> runAll(const Context& ctx, std::map<std::string, Run>& references) {
  const Plan p = plan(ctx);
  std::vector<Case> cases;
  for (const auto& name : p.meshes) {
    const Beam beam = loadBeam(name);
    if (name != "b80") {  // b80's dt = 1e-4 run would take ~35 min single-threaded
      references[name] = femRun(beam, fem::Integrator::Newmark, kReferenceDt);
      writeTrajectory(ctx.outdir / ("traj_fem_newmark_" + name + "_ref_1e-4.csv"), references[name]);
      progress(ctx, "exp2 " + name + " reference FEM Newmark dt=1e-4: " + fixed(references[name].wallS, 1) + " s");
    }
    for (double c : p.cfl.count(name) ? p.cfl.at(name) : std::vector<double>{}) {
      Case k{"meshless CPU", name, "traj_meshless_" + name + "_C" + num(c), 0, c, {}, 0, 0};
      k.run = meshlessRun(beam, c, k.dt);
      cases.push_back(std::move(k));
      progress(ctx, "exp2 " + name + " meshless C=" + num(c) + ": " + fixed(cases.back().run.wallS, 1) + " s" +
                        (cases.back().run.finite ? "" : " (blew up)"));
    }
    for (const auto& [integrator, method, dts] :
         {std::tuple{fem::Integrator::Newmark, "FEM Newmark", p.newmark.at(name)},
          std::tuple{fem::Integrator::BackwardEuler, "FEM backward Euler", p.euler.at(name)}})
      for (double dt : dts) {
        const std::string stem = std::string(method) == "FEM Newmark" ? "newmark" : "euler";
        Case k{method, name, "traj_fem_" + stem + "_" + name + "_dt" + num(dt, 3), dt, 0, femRun(beam, integrator, dt),
               0, 0};
        cases.push_back(std::move(k));
        progress(ctx, "exp2 " + name + " " + method + " dt=" + dtName(dt) + ": " + fixed(cases.back().run.wallS, 1) + " s");
      }
  }
  return cases;
}

void evaluate(const Context& ctx, std::vector<Case>& cases, const std::map<std::string, Run>& references) {
  const auto continuum = [](double t) { return eulerBernoulliTipUz(t, kContinuumSagM, kContinuumF1Hz); };
  for (auto& c : cases) {
    writeTrajectory(ctx.outdir / (c.label + ".csv"), c.run);
    c.errContinuum = relativeRmsError(c.run, continuum, kDuration);
    c.f1Hz = firstSwingFrequency(c.run);
    const auto ref = references.find(c.mesh);
    c.errSameMesh = ref == references.end() ? std::nan("")
                                            : relativeRmsError(c.run, [&](double t) { return tipUzAt(ref->second, t); },
                                                               kDuration);
  }
}

// Per method, the runs no cheaper run beats in error, in order of cost.
Series paretoFront(const std::vector<Case>& cases, const std::string& method, const std::string& label) {
  std::vector<const Case*> runs;
  for (const auto& c : cases)
    if (c.method == method && std::isfinite(c.errContinuum)) runs.push_back(&c);
  std::sort(runs.begin(), runs.end(),
            [](const Case* a, const Case* b) { return a->run.wallPerSimulatedS() < b->run.wallPerSimulatedS(); });
  Series s;
  s.label = label;
  double best = INFINITY;
  for (const Case* c : runs)
    if (c->errContinuum < best) {
      best = c->errContinuum;
      s.x.push_back(c->run.wallPerSimulatedS());
      s.y.push_back(c->errContinuum);
    }
  return s;
}

void plots(const Context& ctx, const std::vector<Case>& cases, const std::map<std::string, Run>& references) {
  Plot p;
  p.title = "Exp. 2: tip u_z error vs cost over 1 s (Pareto front per method)";
  p.xLabel = "wall seconds per simulated second";
  p.yLabel = "relative RMS error of tip u_z vs continuum";
  p.series = {paretoFront(cases, "meshless CPU", "meshless CPU (normal kernel, h = 2, 2 threads)"),
              paretoFront(cases, "FEM Newmark", "corotated FEM, Newmark (1 thread)"),
              paretoFront(cases, "FEM backward Euler", "corotated FEM, backward Euler (1 thread)")};
  p.footer = footer(ctx, "b20/b40/b80, E = 1e8, nu = 0.3, undamped; reference: Euler-Bernoulli modes scaled to CalculiX "
                         "(14.729 mm, 5.0923 Hz)");
  writePlot(ctx.outdir / "error_vs_cost.png", p);

  Plot t;
  t.title = "Exp. 2: tip u_z over the first second";
  t.xLabel = "t (s)";
  t.yLabel = "tip u_z (mm)";
  t.logX = t.logY = false;
  auto add = [&](const std::string& label, const Run& run, bool dashed) {
    Series s{label, {}, {}, true, false, dashed};
    for (const auto& x : run.samples) s.x.push_back(x.t), s.y.push_back(1e3 * x.u.z);
    t.series.push_back(s);
  };
  Run continuum;
  for (int i = 0; i <= 1000; ++i)
    continuum.samples.push_back({i, i * 1e-3, {0, 0, eulerBernoulliTipUz(i * 1e-3, kContinuumSagM, kContinuumF1Hz)}, 0});
  add("continuum reference (Euler-Bernoulli modes, CalculiX sag/f1)", continuum, true);
  const std::string mesh = ctx.quick ? "b20" : "b40";
  if (references.count(mesh)) add("FEM Newmark dt 1e-4, " + mesh, references.at(mesh), false);
  for (const auto& c : cases)
    if (c.mesh == mesh && c.run.finite &&
        (std::abs(c.cfl - 0.3) < 1e-9 || (c.method == "FEM backward Euler" && std::abs(c.dt - 1.0 / 60) < 1e-12)))
      add(c.method + (c.cfl > 0 ? " C = 0.3, " : " dt 1/60, ") + mesh, c.run, false);
  t.legendTopLeft = false;
  t.footer = footer(ctx, "E = 1e8, nu = 0.3, rho = 1000, g = 9.81 along -z from t = 0, no damping");
  writePlot(ctx.outdir / "tip_trajectories.png", t);
}

std::string table(const std::vector<Case>& cases) {
  std::ostringstream md;
  md << "| method | mesh | dt (s) | steps | ms/step | wall s per sim s | ms per 1/60 s frame | first swing f (Hz) | "
        "RMS err vs continuum | RMS err vs same-mesh FEM Newmark 1e-4 |\n|---|---|---:|---:|---:|---:|---:|---:|---:|---:|\n";
  for (const auto& c : cases)
    md << "| " << c.method << (c.cfl > 0 ? " (C = " + num(c.cfl) + ")" : "") << " | " << c.mesh << " | " << dtName(c.dt)
       << " | " << c.run.steps << " | " << num(c.run.msPerStep(), 3) << " | " << num(c.run.wallPerSimulatedS(), 3)
       << " | " << num(1e3 * c.run.wallPerSimulatedS() / 60.0, 3) << " | " << num(c.f1Hz, 3) << " | "
       << (c.run.finite ? num(c.errContinuum, 3) : "unstable") << " | "
       << (std::isnan(c.errSameMesh) ? "-" : c.run.finite ? num(c.errSameMesh, 3) : "unstable") << " |\n";
  return md.str();
}

const Case* cheapestWithin(const std::vector<Case>& cases, const std::string& prefix, double maxError) {
  const Case* best = nullptr;
  for (const auto& c : cases)
    if (c.method.rfind(prefix, 0) == 0 && c.errContinuum <= maxError &&
        (!best || c.run.wallPerSimulatedS() < best->run.wallPerSimulatedS()))
      best = &c;
  return best;
}

// Computed, not hand-written: the sentences follow whatever the runs measured.
std::string findings(const std::vector<Case>& cases) {
  const Case* meshless = cheapestWithin(cases, "meshless", INFINITY);
  for (const auto& c : cases)  // the most accurate meshless run
    if (c.method == "meshless CPU" && c.errContinuum < meshless->errContinuum) meshless = &c;
  std::ostringstream md;
  const auto frameMs = [](const Case& c) { return 1e3 * c.run.wallPerSimulatedS() / 60.0; };
  md << "**Finding.** The most accurate meshless run (" << meshless->mesh << ", C = " << num(meshless->cfl)
     << ") has error " << num(meshless->errContinuum, 2) << " at " << num(frameMs(*meshless), 3)
     << " ms of CPU wall time per 1/60 s frame (" << num(meshless->run.wallPerSimulatedS(), 3)
     << " s per simulated second). ";
  if (const Case* fem = cheapestWithin(cases, "FEM", meshless->errContinuum))
    md << "The cheapest FEM run at least as accurate (" << fem->method << ", " << fem->mesh << ", dt " << dtName(fem->dt)
       << ", error " << num(fem->errContinuum, 2) << ") costs " << num(frameMs(*fem), 3) << " ms per frame; the meshless "
       << "run costs " << num(frameMs(*meshless) / frameMs(*fem), 2) << "x that. (At large dt, Newmark's period "
       << "elongation can cancel a locking mesh's too-high frequency, so one low FEM error is not a convergence "
       << "statement: compare its dt rows on the same mesh.) ";
  else
    md << "No FEM run here reaches that error (linear tets lock in bending, so the FEM's error is bounded below "
          "by its spatial discretisation on these meshes). ";
  md << "The seed reports 1.25 ms (meshless, GPU) against 40 ms (corotated FEM) per frame for its 176-point beam, "
        "meshless/FEM = 0.031. Here, per 1/60 s frame on the same mesh: ";
  for (const auto& c : cases) {
    if (c.method != "meshless CPU" || std::abs(c.cfl - 0.3) > 1e-9 || !c.run.finite) continue;
    for (const auto& f : cases)
      if (f.method == "FEM backward Euler" && f.mesh == c.mesh && std::abs(f.dt - 1.0 / 60) < 1e-12)
        md << c.mesh << " meshless (C = 0.3) " << num(frameMs(c), 3) << " ms vs FEM backward Euler dt 1/60 "
           << num(frameMs(f), 3) << " ms, ratio " << num(frameMs(c) / frameMs(f), 2) << "; ";
  }
  md << "the meshless cost is set by its explicit substeps (dt = C a / c_p), the FEM's by one sparse solve per "
        "frame. The GPU path was not measured here (no GPU on this machine).\n\n";
  return md.str();
}

}  // namespace

std::string errorVsCost(const Context& ctx) {
  std::map<std::string, Run> references;
  std::vector<Case> cases = runAll(ctx, references);
  evaluate(ctx, cases, references);
  std::vector<std::vector<std::string>> rows;
  for (const auto& c : cases)
    rows.push_back({c.method, c.mesh, num(c.dt, 6), num(c.cfl), std::to_string(c.run.steps), num(c.run.msPerStep()),
                    num(c.run.wallPerSimulatedS()), c.run.finite ? "1" : "0", num(c.f1Hz), num(c.errContinuum), num(c.errSameMesh),
                    c.label + ".csv"});
  writeCsv(ctx.outdir / "error_vs_cost.csv",
           {"method", "mesh", "dt", "cfl_C", "steps", "ms_per_step", "wall_s_per_sim_s", "finite", "first_swing_hz",
            "rel_rms_err_continuum", "rel_rms_err_same_mesh_fem", "trajectory"},
           rows);
  plots(ctx, cases, references);
  std::ostringstream md;
  md << "## 2. Error against run time\n\n"
     << "The cantilever starts at rest and gravity switches on at t = 0 (no damping). Each run records the tip "
        "displacement every " << num(1e3 * kSampleEvery) << " ms (every step when dt is longer) for 1 s simulated. "
        "Error = RMS over t in (0, 1] of (u_z - u_ref) divided by the RMS of u_ref, against two references: "
        "(a) the continuum answer, the undamped Euler-Bernoulli modal series of a suddenly loaded cantilever "
        "(4 modes) scaled to CalculiX's finest static sag (14.729 mm) and first frequency (5.0923 Hz), valid "
        "for this small deflection and independent of either discretisation; (b) REFERENCE.md's measure, the "
        "corotated FEM with Newmark dt = 1e-4 on the same mesh (not run on b80: ~35 min). (b) only measures time-"
        "stepping error for the FEM, but for the meshless runs it mixes in the difference between the two spatial "
        "discretisations. Cost = wall seconds per simulated second; the meshless solver uses both threads, the FEM "
        "one (it is single-threaded). Meshless: normal kernel, h = 2 x mean edge, dt = C a / c_p.\n\n"
     << "'first swing f' = 1 / (2 t) with t the first bottom of the tip's swing (continuum: 5.09 Hz); a "
        "frequency error of a few percent dephases the trajectory within the 5 periods of the window, so the RMS "
        "error of a run with the right amplitude and a wrong period approaches 1 or more.\n\n"
     << table(cases) << "\n" << findings(cases) << "![error vs cost](error_vs_cost.png)\n\n![tip trajectories](tip_trajectories.png)\n\n"
     << "Data: `error_vs_cost.csv`, one `traj_*.csv` per run (columns step,t,tip_ux,tip_uy,tip_uz,step_ms).\n\n";
  return md.str();
}

}  // namespace mfem::bench::report
