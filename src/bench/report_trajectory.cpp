// Experiment 2: error against run time. Tip trajectory over 1 s from rest under gravity (undamped),
// relative RMS error of tip u_z against a continuum reference and against the same-mesh FEM
// Newmark dt = 1e-4 run (REFERENCE.md's measure), versus wall time per simulated second, for the
// meshless method on the CPU and the GPU solver and the corotated FEM (report_trajectory_output.cpp
// draws and words the results).
#include "bench/report_experiments.h"
#include "bench/report_gpu.h"
#include "bench/report_trajectory.h"
#include "gl/headless_context.h"

#include <algorithm>
#include <cmath>
#include <map>
#include <memory>
#include <set>
#include <sstream>

namespace mfem::bench::report {
using namespace trajectory;
namespace {

Run femRun(const Beam& beam, fem::Integrator integrator, double dt) {
  fem::CorotatedFem fem(beam.mesh, femMaterial(beamMaterial()), beam.fixed, {0.0, 0.0, -kBeamGravity});
  return runFem(fem, beam.tip, integrator, dt, kDuration, kSampleEvery);
}

// The same settings and dt on both solvers (one precompute rule), so their samples share steps.
Run meshlessRun(const Beam& beam, double safety, bool gpu, double& dt) {
  sim::Settings s = beamSettings(beam, sim::Kernel::Normal, 2.0, 0.0);
  s.spectralSafety = safety;
  if (!gpu) {
    sim::cpu::CpuSolver solver(beam.mesh, s, 0);
    dt = solver.stableDt();
    return runMeshless(solver, beam.tip, dt, kDuration, kSampleEvery);
  }
  sim::gpu::GpuSolver solver(beam.mesh, s);
  dt = solver.stableDt();
  solver.substep(dt);  // untimed warm-up: llvmpipe compiles a program's variant on its first draw
  glFinish();
  solver.reset();
  return runMeshlessGpu(solver, beam.tip, dt, kDuration, kSampleEvery);
}

struct Plan {
  std::vector<std::string> meshes;                    // FEM meshes
  std::map<std::string, std::vector<double>> safety;  // meshless fractions of the stability limit per mesh
  std::map<std::string, std::vector<double>> newmark, euler;  // FEM dt per mesh (reference excluded)
  std::set<std::string> gpuMeshes;                    // meshes whose meshless list also runs on the GPU
};

Plan plan(const Context& ctx) {
  if (ctx.quick)
    return {{"b20"}, {{"b20", {kDefaultSafety, kDefaultSafety / 2}}}, {{"b20", {1e-3, 1.0 / 60}}}, {{"b20", {1e-3, 1.0 / 60}}}, {"b20"}};
  const std::vector<double> dts = {1e-4, 1e-3, 1.0 / 240, 1.0 / 60};
  return {{"b20", "b40", "b80"},
          {{"b20", {kDefaultSafety, kDefaultSafety / 2, kDefaultSafety / 4, kDefaultSafety / 8}},
           {"b40", {kDefaultSafety, kDefaultSafety / 2}}},
          {{"b20", {1e-3, 1.0 / 240, 1.0 / 60}}, {"b40", {1e-3, 1.0 / 240, 1.0 / 60}}, {"b80", {1.0 / 240, 1.0 / 60}}},
          {{"b20", dts}, {"b40", dts}, {"b80", {1.0 / 60}}},
          {"b20", "b40"}};
}

std::vector<Case> runAll(const Context& ctx, std::map<std::string, Run>& references) {
  const Plan p = plan(ctx);
  std::vector<Case> cases;
  for (const auto& name : p.meshes) {
    const Beam beam = loadBeam(name);
    if (name != "b80") {  // b80's dt = 1e-4 run would take tens of minutes single-threaded
      references[name] = femRun(beam, fem::Integrator::Newmark, kReferenceDt);
      writeTrajectory(ctx.outdir / ("traj_fem_newmark_" + name + "_ref_1e-4.csv"), references[name]);
      progress(ctx, "exp2 " + name + " reference FEM Newmark dt=1e-4: " + fixed(references[name].wallS, 1) + " s");
    }
    for (double c : p.safety.count(name) ? p.safety.at(name) : std::vector<double>{})
      for (bool gpu : {false, true}) {
        if (gpu && !p.gpuMeshes.count(name)) continue;
        Case k{gpu ? "meshless GPU" : "meshless CPU", name,
               std::string(gpu ? "traj_meshless_gpu_" : "traj_meshless_") + name + "_s" + num(c), 0, c, {}};
        k.run = meshlessRun(beam, c, gpu, k.dt);
        if (gpu) k.gpuVsCpu = maxRelativeTipDifference(k.run, cases.back().run);  // the CPU run just before
        cases.push_back(std::move(k));
        progress(ctx, "exp2 " + name + " " + cases.back().method + " s=" + num(c) + ": " +
                          fixed(cases.back().run.wallS, 1) + " s" + (cases.back().run.finite ? "" : " (blew up)"));
      }
    for (const auto& [integrator, method, dts] :
         {std::tuple{fem::Integrator::Newmark, "FEM Newmark", p.newmark.at(name)},
          std::tuple{fem::Integrator::BackwardEuler, "FEM backward Euler", p.euler.at(name)}})
      for (double dt : dts) {
        const std::string stem = std::string(method) == "FEM Newmark" ? "newmark" : "euler";
        Case k{method, name, "traj_fem_" + stem + "_" + name + "_dt" + num(dt, 3), dt, 0, femRun(beam, integrator, dt)};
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

}  // namespace

std::string errorVsCost(const Context& ctx) {
  gl::HeadlessContext context;  // the GPU runs' solver needs a current GL 4.5 context
  const std::string device = gpuDeviceName();
  std::map<std::string, Run> references;
  std::vector<Case> cases = runAll(ctx, references);
  evaluate(ctx, cases, references);
  const Table runs = table(cases);
  runs.writeCsv(ctx.outdir / "error_vs_cost.csv");
  plots(ctx, cases, references, device);
  std::ostringstream md;
  md << "## 2. Error against run time\n\n"
     << "The cantilever starts at rest and gravity switches on at t = 0 (no damping). Each run records the tip "
        "displacement every " << num(1e3 * kSampleEvery) << " ms (every step when dt is longer) for 1 s simulated. "
        "Error = RMS over t in (0, 1] of (u_z - u_ref) divided by the RMS of u_ref, against two references: "
        "(a) the continuum answer, the undamped Euler-Bernoulli modal series of a suddenly loaded cantilever "
        "(4 modes) scaled to CalculiX's finest static sag (" << num(1e3 * kContinuumSagM, 5) << " mm) and first frequency ("
     << num(kContinuumF1Hz, 5) << " Hz), valid "
        "for this small deflection and independent of either discretisation; (b) REFERENCE.md's measure, the "
        "corotated FEM with Newmark dt = 1e-4 on the same mesh (not run on b80: ~35 min). (b) only measures time-"
        "stepping error for the FEM, but for the meshless runs it mixes in the difference between the two spatial "
        "discretisations. Cost = wall seconds per simulated second; the meshless solver uses both threads, the FEM "
        "one (it is single-threaded). Meshless: normal kernel, h = 2 x mean edge, dt = s x the stability limit 2 / omega_max (s = " << num(kDefaultSafety) << " is the automatic rule's default); 'meshless GPU' is "
        "the float32 transform-feedback solver on "
     << device << " with the same settings and dt: each batch of substeps between two samples ends with glFinish "
        "inside the timer, and only the tip's vec4 is read back, outside it.\n\n"
     << "'first swing f' = 1 / (2 t) with t the first bottom of the tip's swing (continuum: 5.09 Hz); a "
        "frequency error of a few percent dephases the trajectory within the 5 periods of the window, so the RMS "
        "error of a run with the right amplitude and a wrong period approaches 1 or more.\n\n"
     << runs.markdown() << "\n" << findings(cases, device, gpuIsSoftware()) << "![error vs cost](error_vs_cost.png)\n\n![tip trajectories](tip_trajectories.png)\n\n"
     << "Data: `error_vs_cost.csv`, one `traj_*.csv` per run (columns step,t,tip_ux,tip_uy,tip_uz,step_ms).\n\n";
  return md.str();
}

}  // namespace mfem::bench::report
