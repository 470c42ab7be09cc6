// Experiment 2's output: the Pareto plot of error against cost, the tip trajectories, the table and
// the computed findings (the sentences follow whatever the runs measured).
#include "bench/report_plot.h"
#include "bench/report_trajectory.h"

#include <algorithm>
#include <cmath>
#include <sstream>

namespace mfem::bench::report::trajectory {
namespace {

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

const Case* cheapestWithin(const std::vector<Case>& cases, const std::string& prefix, double maxError) {
  const Case* best = nullptr;
  for (const auto& c : cases)
    if (c.method.rfind(prefix, 0) == 0 && c.errContinuum <= maxError &&
        (!best || c.run.wallPerSimulatedS() < best->run.wallPerSimulatedS()))
      best = &c;
  return best;
}

// The GPU runs against their CPU twins: the same trajectory to float precision, and the cost.
std::string gpuFindings(const std::vector<Case>& cases, const std::string& gpuDevice, bool gpuSoftware) {
  std::ostringstream md;
  md << "**GPU.** The float32 GPU solver on " << gpuDevice << " against the double-precision CPU run with the same "
        "mesh and dt (max over the samples of |u_z,GPU - u_z,CPU| / max |u_z,CPU|; RMS errors as in the table):";
  for (std::size_t i = 1; i < cases.size(); ++i) {
    const Case &g = cases[i], &c = cases[i - 1];  // each GPU run follows its CPU twin
    if (g.method != "meshless GPU" || c.method != "meshless CPU") continue;
    md << " " << g.mesh << " s = " << num(g.safety) << ": difference " << num(g.gpuVsCpu, 2) << ", error "
       << num(g.errContinuum, 3) << " vs " << num(c.errContinuum, 3) << ", " << num(g.run.wallPerSimulatedS(), 3)
       << " vs " << num(c.run.wallPerSimulatedS(), 3) << " wall s per simulated s (GPU/CPU "
       << num(g.run.wallPerSimulatedS() / c.run.wallPerSimulatedS(), 2) << ");";
  }
  md << (gpuSoftware ? " llvmpipe runs the GL passes on the same 2 CPU cores as the CPU solver, so its cost says how "
                       "the GPU code path performs in software, not what a GPU would do; the paper's GPU claim is not "
                       "tested here."
                     : " the GPU rows ran on a hardware GPU.")
     << "\n\n";
  return md.str();
}

}  // namespace

std::string dtName(double dt) {
  if (std::abs(dt - 1.0 / 60.0) < 1e-12) return "1/60";
  if (std::abs(dt - 1.0 / 240.0) < 1e-12) return "1/240";
  return num(dt, 3);
}

void plots(const Context& ctx, const std::vector<Case>& cases, const std::map<std::string, Run>& references,
           const std::string& gpuDevice) {
  Plot p;
  p.title = "Exp. 2: tip u_z error vs cost over 1 s (Pareto front per method)";
  p.xLabel = "wall seconds per simulated second";
  p.yLabel = "relative RMS error of tip u_z vs continuum";
  p.series = {paretoFront(cases, "meshless CPU", "meshless CPU (normal kernel, h = 2, 2 threads)"),
              paretoFront(cases, "meshless GPU", "meshless GPU (same settings, float32, " + gpuDevice + ")"),
              paretoFront(cases, "FEM Newmark", "corotated FEM, Newmark (1 thread)"),
              paretoFront(cases, "FEM backward Euler", "corotated FEM, backward Euler (1 thread)")};
  p.footer = footer(ctx, "b20/b40/b80, " + materialText(beamMaterial()) + ", undamped; reference: "
                         "Euler-Bernoulli modes scaled to CalculiX (" + num(1e3 * kContinuumSagM, 5) + " mm, " +
                         num(kContinuumF1Hz, 5) + " Hz)");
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
  for (const auto& c : cases)  // the GPU runs would hide under their CPU twins: see the check instead
    if (c.mesh == mesh && c.run.finite && c.method != "meshless GPU" &&
        (std::abs(c.safety - kDefaultSafety) < 1e-9 || (c.method == "FEM backward Euler" && std::abs(c.dt - 1.0 / 60) < 1e-12)))
      add(c.method + (c.safety > 0 ? " automatic dt, " : " dt 1/60, ") + mesh, c.run, false);
  t.footer = footer(ctx, materialText(beamMaterial()) + ", g = " + acceleration({0.0, 0.0, -kBeamGravity}) +
                             " from t = 0, no damping");
  writePlot(ctx.outdir / "tip_trajectories.png", t);
}

Table table(const std::vector<Case>& cases) {
  Table t({{"method"}, {"mesh"}, {"dt", "dt (s)", Align::Right}, {"safety", ""}, {"steps", Align::Right},
           {"ms_per_step", "ms/step", Align::Right}, {"wall_s_per_sim_s", "wall s per sim s", Align::Right},
           {"", "ms per 1/60 s frame", Align::Right}, {"finite", ""}, {"first_swing_hz", "first swing f (Hz)", Align::Right},
           {"rel_rms_err_continuum", "RMS err vs continuum", Align::Right},
           {"rel_rms_err_same_mesh_fem", "RMS err vs same-mesh FEM Newmark 1e-4", Align::Right},
           {"gpu_vs_cpu_max_rel_diff", ""}, {"trajectory", ""}});
  for (const auto& c : cases) {
    const double wall = c.run.wallPerSimulatedS();
    t.add({{c.method, c.method + (c.safety > 0 ? " (s = " + num(c.safety) + ")" : "")}, c.mesh, {num(c.dt, 6), dtName(c.dt)},
           c.safety, c.run.steps, rounded(c.run.msPerStep(), 3), rounded(wall, 3),
           {"", num(1e3 * wall / 60.0, 3)}, c.run.finite, rounded(c.f1Hz, 3),
           {num(c.errContinuum), c.run.finite ? num(c.errContinuum, 3) : "unstable"},
           {num(c.errSameMesh), std::isnan(c.errSameMesh) ? "-" : c.run.finite ? num(c.errSameMesh, 3) : "unstable"},
           c.gpuVsCpu, c.label + ".csv"});
  }
  return t;
}

// Computed, not hand-written: the sentences follow whatever the runs measured.
std::string findings(const std::vector<Case>& cases, const std::string& gpuDevice, bool gpuSoftware) {
  const Case* meshless = cheapestWithin(cases, "meshless CPU", INFINITY);
  for (const auto& c : cases)  // the most accurate meshless run
    if (c.method == "meshless CPU" && c.errContinuum < meshless->errContinuum) meshless = &c;
  std::ostringstream md;
  const auto frameMs = [](const Case& c) { return 1e3 * c.run.wallPerSimulatedS() / 60.0; };
  md << "**Finding.** The most accurate meshless run (" << meshless->mesh << ", s = " << num(meshless->safety)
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
  md << "The paper reports 1.25 ms (meshless, GPU) against 40 ms (corotated FEM) per frame for its 176-point beam, "
        "meshless/FEM = 0.031. Here, per 1/60 s frame on the same mesh: ";
  for (const auto& c : cases) {
    if (c.method != "meshless CPU" || std::abs(c.safety - kDefaultSafety) > 1e-9 || !c.run.finite) continue;
    for (const auto& f : cases)
      if (f.method == "FEM backward Euler" && f.mesh == c.mesh && std::abs(f.dt - 1.0 / 60) < 1e-12)
        md << c.mesh << " meshless (automatic dt) " << num(frameMs(c), 3) << " ms vs FEM backward Euler dt 1/60 "
           << num(frameMs(f), 3) << " ms, ratio " << num(frameMs(c) / frameMs(f), 2) << "; ";
  }
  md << "the meshless cost is set by its explicit substeps (dt = s x 2 / omega_max), the FEM's by one sparse solve per "
        "frame.\n\n";
  return md.str() + gpuFindings(cases, gpuDevice, gpuSoftware);
}

}  // namespace mfem::bench::report::trajectory
