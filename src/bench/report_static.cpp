// Experiment 1: static cantilever tip sag against CalculiX (REFERENCE.md) for the meshless method
// (each kernel, several support radii; damped dynamics run to rest) on the CPU reference and, for the
// normal kernel at the default support, on the GPU solver; and the corotated FEM.
#include "bench/report_experiments.h"
#include "bench/report_gpu.h"
#include "bench/report_plot.h"
#include "bench/report_runs.h"
#include "bench/report_table.h"
#include "gl/headless_context.h"

#include <cmath>
#include <map>
#include <sstream>

namespace mfem::bench::report {
namespace {

struct Row {
  std::string method, kernel, mesh, model = "-";  // model: the meshless rows' material.model
  double support = 0, points = 0, sagMm = 0, errorPct = 0, simS = 0, wallS = 0;
  int substeps = 0;
  bool converged = false;
};

// paper: the paper's formulation (no tet stabilisation, material.stabilization = 0) instead of the default.
// A model other than StVK (the default) is named in the method by its key: "meshless CPU (corotated)".
Row meshlessRow(const Beam& beam, sim::Kernel kernel, double support, bool gpu, bool paper = false,
                sim::MaterialModel model = sim::MaterialModel::StVK) {
  Settled s;
  sim::Settings settings = beamSettleSettings(beam, kernel, support);
  if (paper) settings.material.stabilization = 0.0;
  settings.material.model = model;
  if (gpu) {
    sim::gpu::GpuSolver solver(beam.mesh, settings);
    s = settleMeshlessGpu(solver, beam.tip, kBeamRestTolerance, kBeamMaxSettleTime);
  } else {
    sim::cpu::CpuSolver solver(beam.mesh, settings, 0);
    s = settleMeshless(solver, beam.tip, kBeamRestTolerance, kBeamMaxSettleTime);
  }
  const std::string modelTag = model == sim::MaterialModel::StVK ? "" : std::string(" (") + modelName(model) + ")";
  Row r{std::string(gpu ? "meshless GPU" : "meshless CPU") + (paper ? " (paper, c = 0)" : "") + modelTag, kernelName(kernel), beam.name, modelName(model), support,
        double(beam.mesh.position.size()), -1e3 * s.u.z, 0, s.time, s.wallS, s.substepsPerFrame,
        s.converged && s.finite};
  r.errorPct = 100.0 * (r.sagMm - beam.calculixSagMm) / beam.calculixSagMm;
  return r;
}

Row femRow(const Beam& beam) {
  fem::CorotatedFem fem(beam.mesh, femMaterial(beamMaterial()), beam.fixed, {0.0, 0.0, -kBeamGravity});
  const fem::StaticResult res = fem.solveStatic();
  Row r{"corotated FEM", "-", beam.name, "-", 0, double(beam.mesh.position.size()),
        -1e3 * fem.displacement(beam.tip).z, 0, 0, 1e-3 * fem.counters().lastStepMs, 0, res.converged};
  r.errorPct = 100.0 * (r.sagMm - beam.calculixSagMm) / beam.calculixSagMm;
  return r;
}

// static_sag.csv and the section's table: the CSV keeps full precision, the Markdown rounds.
Table table(const std::vector<Row>& rows) {
  Table t({{"method"}, {"kernel"}, {"support", "h / mean edge", Align::Right}, {"mesh"}, {"points", Align::Right},
           {"sag_mm", "tip sag (mm)", Align::Right}, {"error_vs_calculix_pct", "vs CalculiX", Align::Right},
           {"", "substeps/frame", Align::Right}, {"settle_sim_s", "settled after (s sim)", Align::Right},
           {"wall_s", "wall (s)", Align::Right}, {"substeps_per_frame", ""}, {"converged", ""}, {"model", ""}});
  for (const auto& r : rows)
    t.add({r.method, r.kernel, {num(r.support), r.support > 0 ? num(r.support) : "-"}, r.mesh, r.points,
           {num(r.sagMm, 6), fixed(r.sagMm, 3) + (r.converged ? "" : " (not settled)")},
           {num(r.errorPct, 4), signedPercent(r.errorPct)}, {"", r.substeps ? std::to_string(r.substeps) : "-"},
           {num(r.simS), r.simS > 0 ? fixed(r.simS, 2) : "-"}, {num(r.wallS), fixed(r.wallS, 1)}, r.substeps,
           r.converged, r.model});
  return t;
}

void plotConvergence(const Context& ctx, const std::vector<Row>& rows, double plotSupport) {
  Plot p;
  p.title = "Exp. 1: static tip sag error vs CalculiX C3D20R (b20/b40/b80 beams)";
  p.xLabel = "points (mesh vertices)";
  p.yLabel = "|sag error| vs CalculiX (%)";
  std::map<std::string, Series> series;
  for (const auto& r : rows) {
    if (r.method != "corotated FEM" && std::abs(r.support - plotSupport) > 1e-9) continue;
    const std::string label = r.method == "corotated FEM"
                                  ? "corotated linear-tet FEM (static)"
                                  : r.method + ", " + r.kernel + " kernel, h = " + num(plotSupport) + " x mean edge";
    series[label].label = label;
    series[label].dashed = r.method == "meshless GPU";  // it lies on its CPU twin: dashes show both
    series[label].x.push_back(r.points);
    series[label].y.push_back(std::abs(r.errorPct));
  }
  for (auto& [label, s] : series) p.series.push_back(s);
  p.footer = footer(ctx, materialText(beamMaterial()) + ", g = " + acceleration({0.0, 0.0, -kBeamGravity}) +
                             "; meshless: damped (c = 2 omega_1) to rest, "
                         "automatic substeps");
  writePlot(ctx.outdir / "static_convergence.png", p);
}

void plotSupports(const Context& ctx, const std::vector<Row>& rows) {
  Plot p;
  p.title = "Exp. 1: meshless static sag error vs support radius";
  p.xLabel = "support radius h / mean tet edge";
  p.yLabel = "sag error vs CalculiX (%)";
  p.logX = p.logY = false;
  std::map<std::string, Series> series;
  for (const auto& r : rows) {
    if (r.method.rfind("meshless CPU", 0) != 0) continue;
    const std::string label = r.mesh + ", " + r.kernel + " kernel" + r.method.substr(std::string("meshless CPU").size());
    series[label].label = label;
    series[label].x.push_back(r.support);
    series[label].y.push_back(r.errorPct);
  }
  for (auto& [label, s] : series)
    if (s.x.size() > 1) p.series.push_back(s);
  if (p.series.empty()) return;  // --quick runs one support only
  p.footer = footer(ctx, "E = " + modulus(kBeamE) + ", nu = " + num(kBeamNu) +
                             "; positive = softer than CalculiX; damped to rest as in the table");
  writePlot(ctx.outdir / "static_support.png", p);
}

// Which (mesh, kernel, support) runs fit the time budget. Cost per simulated second grows ~13x per
// mesh refinement (8x points, 2x substeps) and ~linearly with the neighbour count (h^3).
bool included(const Context& ctx, const std::string& mesh, sim::Kernel kernel, double support) {
  const bool isDefault = std::abs(support - 2.0) < 1e-9;
  if (ctx.quick) return mesh == "b20" ? isDefault : isDefault && kernel == sim::Kernel::Normal;
  if (mesh == "b80") return isDefault && kernel == sim::Kernel::Normal;
  if (mesh == "b40") return kernel == sim::Kernel::Normal ? support <= 2.5 : isDefault;
  return true;
}

// GPU rows: the normal kernel at the default support; --quick on b20 only.
bool includedGpu(const Context& ctx, const std::string& mesh, sim::Kernel kernel, double support) {
  return kernel == sim::Kernel::Normal && std::abs(support - 2.0) < 1e-9 && (!ctx.quick || mesh == "b20");
}

// Float32 GPU against the double CPU reference, same mesh / kernel / support: one line per GPU row.
std::string gpuCheck(const std::vector<Row>& rows, const std::string& device) {
  std::ostringstream md;
  md << "GPU check (float32 on " << device << " against the double-precision CPU reference, same settings): ";
  for (const auto& g : rows) {
    if (g.method != "meshless GPU") continue;
    for (const auto& c : rows)
      if (c.method == "meshless CPU" && c.mesh == g.mesh && c.kernel == g.kernel && c.support == g.support)
        md << g.mesh << " sag " << fixed(g.sagMm, 4) << " vs " << fixed(c.sagMm, 4) << " mm, difference "
           << num(g.sagMm - c.sagMm, 2) << " mm (" << num(std::abs(g.sagMm - c.sagMm) / c.sagMm, 2)
           << " relative), wall " << fixed(g.wallS, 1) << " vs " << fixed(c.wallS, 1) << " s; ";
  }
  md << "both settle to the same rest criterion, so part of the difference is where each stopped.\n\n";
  return md.str();
}

}  // namespace

std::string staticAccuracy(const Context& ctx) {
  const std::vector<std::string> meshes = ctx.quick ? std::vector<std::string>{"b20", "b40"}
                                                    : std::vector<std::string>{"b20", "b40", "b80"};
  const std::vector<double> supports = ctx.quick ? std::vector<double>{2.0} : std::vector<double>{1.5, 2.0, 2.5, 3.0};
  const sim::Kernel kernels[] = {sim::Kernel::Normal, sim::Kernel::Spiky, sim::Kernel::Blobby};
  constexpr double kPlotSupport = 2.0;  // the default support; the convergence plot follows it
  std::vector<Row> rows;
  gl::HeadlessContext context;  // the GPU rows' solver needs a current GL 4.5 context
  const std::string device = gpuDeviceName();
  for (const auto& name : meshes) {
    const Beam beam = loadBeam(name);
    rows.push_back(femRow(beam));
    progress(ctx, "exp1 " + name + " corotated FEM static: sag " + fixed(rows.back().sagMm, 3) + " mm");
    for (sim::Kernel k : kernels)
      for (double h : supports) {
        if (!included(ctx, name, k, h)) continue;
        for (bool gpu : {false, true}) {
          if (gpu && !includedGpu(ctx, name, k, h)) continue;
          rows.push_back(meshlessRow(beam, k, h, gpu));
          progress(ctx, "exp1 " + name + " " + rows.back().method + " " + kernelName(k) + " h=" + num(h) + ": sag " +
                            fixed(rows.back().sagMm, 4) + " mm, " + fixed(rows.back().wallS, 1) + " s");
        }
        if (k == sim::Kernel::Normal && (std::abs(h - 2.0) < 1e-9 || !ctx.quick) && included(ctx, name, k, h)) {
          rows.push_back(meshlessRow(beam, k, h, false, true));
          progress(ctx, "exp1 " + name + " " + rows.back().method + " h=" + num(h) + ": sag " + fixed(rows.back().sagMm, 4) + " mm");
        }
        // The other material models at the defaults (normal kernel, h = 2; --quick: b20 only).
        if (k == sim::Kernel::Normal && std::abs(h - 2.0) < 1e-9 && (!ctx.quick || name == "b20"))
          for (sim::MaterialModel model : materialModelList()) {
            if (model == sim::MaterialModel::StVK) continue;
            rows.push_back(meshlessRow(beam, k, h, false, false, model));
            progress(ctx, "exp1 " + name + " " + rows.back().method + " h=" + num(h) + ": sag " + fixed(rows.back().sagMm, 4) +
                              " mm, " + fixed(rows.back().wallS, 1) + " s");
          }
      }
  }
  const Table sags = table(rows);
  sags.writeCsv(ctx.outdir / "static_sag.csv");
  plotConvergence(ctx, rows, kPlotSupport);
  plotSupports(ctx, rows);
  std::ostringstream md;
  md << "## 1. Static cantilever accuracy\n\n"
     << "Tip sag of the REFERENCE.md cantilever (1 x 0.1 x 0.1 m, " << materialText(beamMaterial())
     << ", self-weight along -z) against CalculiX's converged 20-node-brick answer for the same hex grid "
        "(b20 14.680, b40 14.716, b80 14.729 mm; Euler-Bernoulli 14.715 mm). The meshless solver has no static "
        "solve: it runs the dynamic solver (automatic substeps) with "
        "mass-proportional damping c = 2 omega_1 (critical for the first bending mode, which leaves the "
        "equilibrium unchanged) frame by frame (1/60 s) until the tip u_z changes by less than "
        << num(kBeamRestTolerance) << " relative in each of 5 consecutive frames (at most " << num(kBeamMaxSettleTime)
        << " s simulated). The FEM baseline is the corotated linear-tet static solve (re-rotation until the "
        "force residual is 1e-6 of the load). 'meshless CPU' is the double-precision reference at the defaults (StVK, tet stabilisation c = "
     << num(sim::Material{}.stabilization) << "; the '(paper, c = 0)' rows are the paper's formulation without it; "
        "the rows tagged with another model key (" << otherModelLabels() << ") the other material models at the defaults, normal kernel, h = 2) "
        "(`sim::cpu::CpuSolver`, both threads), 'meshless GPU' the float32 transform-feedback solver "
        "(`sim::gpu::GpuSolver`) on "
     << device << (gpuIsSoftware() ? ", i.e. on the same CPU cores through a software GL driver" : "")
     << "; its wall time includes a glFinish per frame, the tip readback after each frame is not timed.\n\n"
     << sags.markdown() << "\n" << gpuCheck(rows, device) << "\n![static convergence](static_convergence.png)\n\n"
     << (ctx.quick ? "" : "![static support](static_support.png)\n\n") << "Data: `static_sag.csv`.\n\n";
  return md.str();
}

}  // namespace mfem::bench::report
