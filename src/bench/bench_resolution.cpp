// meshless-bench resolution OUTDIR [--points n1,n2,...] [--cases liver,raptor] [--frames N] [--cost-only] [--no-calculix]: the
// simulation-resolution knob's trade (scene key simulation.points, docs/DESIGN.md section 6, Simulation resolution). For
// each point count: static accuracy and the cost of a simulated frame on both backends. Statics are
// StVK (CalculiX's material) against the case's CalculiX C3D10 NLGEOM reference (report::organReference,
// cached in OUTDIR/calculix), max |u| and L2 error at the native surface vertices:
//   liver:  the organ experiment's liver case (report experiment 6);
//   raptor: raptor.json under gravity (feet clamped as shipped) with E = 1 GPa: the body is 16 m long, and
//           the shipped 10 kPa body folds under its own weight while at 10 MPa its tail sags so far that
//           CalculiX NLGEOM cuts its first increment to 1/64 and the meshless run does not settle; also
//           against the run on all its vertices: the displacement of the head and the tail tip (the two
//           vertices farthest apart along the body's longest axis).
// Cost: ms per simulated frame of the shipped scene's own settings (gravity on), after 20 frames of
// sag: the CPU reference (both threads) and the GPU path (GpuSolver + the mapping pass, glFinish per
// batch) on whatever GL the EGL context gets. --cost-only: the cost columns alone (no statics, no
// CalculiX), to re-time a sweep on a quiet or another machine. --no-calculix: the raptor's statics
// against its run on all vertices alone, without its C3D10 reference (a 24,000-point NLGEOM solve). A table on stdout, OUTDIR/resolution_sweep.csv and .png;
// --plot CSV only re-draws OUTDIR/resolution_sweep.png from a sweep's CSV.
#include "app/simulation.h"
#include "app/paths.h"
#include "app/resolution_table.h"
#include "bench/organ_cases.h"
#include "bench/registry.h"
#include "bench/resolution_sweep.h"
#include "bench/report_plot.h"
#include "bench/report_runs.h"
#include "gl/headless_context.h"
#include "mesh/load_mesh.h"
#include "mesh/mesh_stats.h"
#include "mesh/resample.h"
#include "sim/scene.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <fstream>

namespace mfem::bench {
namespace {

using Clock = std::chrono::steady_clock;
double secondsSince(Clock::time_point t) { return std::chrono::duration<double>(Clock::now() - t).count(); }

struct Cost {
  std::size_t points = 0;
  int substeps = 0;
  double cpuMs = 0.0, gpuMs = 0.0, gpuMapMs = 0.0;
};

// ms per simulated frame on both backends, the rendered mesh mapped every frame as the viewer does.
Cost frameCost(const mesh::TetMesh& render, const sim::Settings& settings, std::size_t points, const std::string& name,
               int frames) {
  Cost c;
  const sim::SimulationPoints choice{points, {}};
  constexpr int kSag = 20;  // frames into the sag before timing: the motion users watch
  for (const app::Backend backend : {app::Backend::Cpu, app::Backend::Gpu}) {
    std::unique_ptr<app::Simulation> sim = app::makeSimulation(backend, render, settings, choice, name);
    for (int f = 0; f < kSag; ++f) sim->step(settings, 0);
    glFinish();
    const Clock::time_point t0 = Clock::now();
    for (int f = 0; f < frames; ++f) {
      sim->step(settings, 0);
      if (backend == app::Backend::Gpu) sim->positionBuffer();  // the mapping pass, as a drawn frame runs it
    }
    glFinish();
    const double ms = 1e3 * secondsSince(t0) / frames;
    if (backend == app::Backend::Cpu) {
      c.cpuMs = ms;
      c.points = sim->pointCount();
      c.substeps = sim->substepsPerFrame();
      continue;
    }
    c.gpuMs = ms;
    if (points == 0) continue;  // nothing is mapped
    const Clock::time_point t1 = Clock::now();
    for (int f = 0; f < frames; ++f) {
      sim->reset();  // marks the mapped buffers stale; the next positionBuffer() maps again
      sim->positionBuffer();
    }
    glFinish();
    const Clock::time_point t2 = Clock::now();
    for (int f = 0; f < frames; ++f) sim->reset();
    glFinish();
    c.gpuMapMs = 1e3 * (std::chrono::duration<double>(t2 - t1).count() - secondsSince(t2)) / frames;
  }
  return c;
}

// The two vertices farthest apart along the longest axis of the rest bounds.
std::pair<std::uint32_t, std::uint32_t> extremes(const mesh::TetMesh& m) {
  const mesh::Box b = mesh::boundingBox(m.position);
  const glm::dvec3 e = b.max - b.min;
  const int axis = e.x >= e.y && e.x >= e.z ? 0 : (e.y >= e.z ? 1 : 2);
  std::uint32_t lo = 0, hi = 0;
  for (std::uint32_t i = 0; i < m.position.size(); ++i) {
    if (m.position[i][axis] < m.position[lo][axis]) lo = i;
    if (m.position[i][axis] > m.position[hi][axis]) hi = i;
  }
  return {lo, hi};
}

// The knob's trade in one figure from the sweep's CSV: |static error| against CPU ms per simulated
// frame, a line per body (its full-resolution reference row has no error and is left out).
void plotSweep(const std::filesystem::path& csv, const std::filesystem::path& png) {
  if (!std::filesystem::exists(csv)) throw std::runtime_error(csv.string() + ": cannot open");
  std::vector<report::Series> series;
  // The rows with an error, as the viewer's note reads them: against CalculiX where the body has a
  // reference, else its head against all its vertices.
  for (const app::ResolutionRow& r : app::loadResolutionTable(csv)) {
    const std::string label = r.body + (r.againstCalculix ? ": max |u| vs CalculiX C3D10" : ": head vs all its vertices");
    if (series.empty() || series.back().label != label) series.push_back({label, {}, {}});
    series.back().x.push_back(r.cpuMs);
    series.back().y.push_back(std::abs(r.errorPct));
  }
  for (report::Series& s : series) {  // along the cost axis: the line then reads as the trade
    std::vector<std::size_t> order(s.x.size());
    for (std::size_t i = 0; i < order.size(); ++i) order[i] = i;
    std::sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) { return s.x[a] < s.x[b]; });
    report::Series sorted{s.label, {}, {}};
    for (const std::size_t i : order) sorted.x.push_back(s.x[i]), sorted.y.push_back(s.y[i]);
    s = std::move(sorted);
  }
  report::Plot plot;
  plot.logY = false;
  plot.title = "Simulation points: static error against cost (meshless-bench resolution)";
  plot.xLabel = "CPU ms per simulated frame (shipped scene)";
  plot.yLabel = "|static error| (%)";
  plot.footer = {"StVK statics, c = " + report::num(sim::Material{}.stabilization) + ", h = 2; each marker one simulation-point count (" + csv.filename().string() + ")"};
  plot.series = std::move(series);
  report::writePlot(png, plot);
}

// The sweep's plot when a row has an error to draw (a cost-only sweep has none); true when drawn.
bool plotIfAny(const std::filesystem::path& outdir) {
  for (const app::ResolutionRow& r : app::loadResolutionTable(outdir / "resolution_sweep.csv"))
    if (std::isfinite(r.errorPct)) {
      plotSweep(outdir / "resolution_sweep.csv", outdir / "resolution_sweep.png");
      return true;
    }
  return false;
}

int benchResolution(const std::vector<std::string>& args) {
  if (args.empty() || args[0].empty() || args[0].rfind("-", 0) == 0) {  // no OUTDIR, or an option where it belongs
    std::fprintf(stderr, "usage: meshless-bench resolution OUTDIR [--points n1,n2] [--cases liver,raptor] [--frames N] [--cost-only] [--no-calculix]\n");
    return 2;
  }
  report::Context ctx;
  ctx.outdir = args[0];
  ctx.quick = true;  // organCases: the liver alone
  std::vector<std::size_t> points{0, 500, 1000, 2000, 4000, 8000};
  std::string cases = "liver,raptor";
  int frames = 10;
  bool costOnly = false, noCalculix = false;
  for (std::size_t a = 1; a + 1 < args.size(); ++a)
    if (args[a] == "--plot") {  // re-plot a sweep's CSV without re-running it
      plotSweep(args[a + 1], ctx.outdir / "resolution_sweep.png");
      return 0;
    }
  for (std::size_t a = 1; a < args.size(); ++a) {
    if (args[a] == "--points" && a + 1 < args.size()) {
      points.clear();
      for (const std::string& n : report::splitCommas(args[++a])) points.push_back(std::size_t(std::stoul(n)));
    }
    else if (args[a] == "--cases" && a + 1 < args.size()) cases = args[++a];
    else if (args[a] == "--frames" && a + 1 < args.size()) frames = std::stoi(args[++a]);
    else if (args[a] == "--cost-only") costOnly = true;
    else if (args[a] == "--no-calculix") noCalculix = true;
  }
  resolutionSweep(ctx, points, cases, frames, costOnly, noCalculix);
  return 0;
}

}  // namespace

ResolutionSweep resolutionSweep(report::Context ctx, const std::vector<std::size_t>& points, const std::string& cases,
                                int frames, bool costOnly, bool noCalculix) {
  ResolutionSweep sweep;
  std::filesystem::create_directories(ctx.outdir);
  gl::HeadlessContext context(64, 64);
  std::ofstream csv(ctx.outdir / "resolution_sweep.csv");
  csv << "case,render_vertices,requested,points,substeps,cpu_ms_per_frame,gpu_ms_per_frame,gpu_map_ms,max_u_error_pct,l2,"
         "head_vs_all_pct,tail_vs_all_pct,inverted\n";
  report::echo(sweep.markdown, "| case | rendered vertices | simulation points | substeps/frame | CPU ms/frame | GPU ms/frame | "
                               "mapping ms | static error | inverted render tets |\n|---|---:|---:|---:|---:|---:|---:|---|---:|\n");
  const auto emit = [&](const std::string& name, std::size_t vertices, std::size_t requested, const Cost& c,
                        double err, double l2, double head, double tail, std::size_t inverted, const std::string& words) {
    char line[512];
    std::snprintf(line, sizeof line, "| %s | %zu | %zu%s | %d | %.1f | %.1f | %s | %s | %zu |\n", name.c_str(), vertices,
                  c.points, requested == 0 ? " (all)" : "", c.substeps, c.cpuMs, c.gpuMs,
                  requested == 0 ? "-" : report::fixed(c.gpuMapMs, 2).c_str(), words.c_str(), inverted);
    report::echo(sweep.markdown, line);
    sweep.rows.push_back({name, vertices, requested, c.points, c.substeps, c.cpuMs, c.gpuMs, c.gpuMapMs, err, l2, head,
                          tail, inverted});
    csv << name << ',' << vertices << ',' << requested << ',' << c.points << ',' << c.substeps << ',' << c.cpuMs << ','
        << c.gpuMs << ',' << c.gpuMapMs << ',' << err << ',' << l2 << ',' << head << ',' << tail << ',' << inverted << '\n';
  };
  if (cases.find("liver") != std::string::npos) {
    const report::OrganCase liver = report::organCases(ctx).front();
    ctx.quick = false;  // the refined reference, not the native mesh's C3D10 alone
    const sim::Scene scene = sim::loadScene(app::dataDir() / "scenes" / "liver.json");
    for (const std::size_t n : points) {
      if (costOnly) {
        const Cost c = frameCost(liver.mesh, scene.settings, n, "liver.json", frames);
        emit("liver", liver.mesh.position.size(), n, c, NAN, NAN, NAN, NAN, 0, "(cost only)");
        continue;
      }
      const report::OrganReference ref = report::organReference(ctx, liver);
      const report::OrganRun r = report::settleOrgan(liver, liver.settings, report::watchedVertex(liver, ref), n);
      const report::OrganError e = report::organError(ref, r.displacement);
      const Cost c = frameCost(liver.mesh, scene.settings, n, "liver.json", frames);
      emit("liver", liver.mesh.position.size(), n, c, e.maxUErrorPct, e.l2, NAN, NAN, r.invertedTets,
           "max|u| " + report::signedPercent(e.maxUErrorPct) + ", L2 " + report::fixed(e.l2, 3) + " vs C3D10" +
               (r.converged ? "" : ", not settled"));
    }
  }
  if (cases.find("raptor") != std::string::npos) {
    sim::Scene scene = sim::loadScene(app::dataDir() / "scenes" / "raptor.json");
    if (!std::filesystem::exists(scene.mesh)) {
      std::fprintf(stderr, "%s absent: raptor skipped\n", scene.mesh.string().c_str());
      sweep.skipped = scene.mesh.string() + " absent: raptor skipped";
      csv.close();
      sweep.plotted = plotIfAny(ctx.outdir);
      return sweep;
    }
    const mesh::TetMesh raptor = mesh::loadMesh(scene.mesh);
    scene.settings.gravity = {0.0, -9.81, 0.0};
    report::OrganCase c{"raptor", "raptor/raptorTetra_19409.vtu", "feet clamped", raptor, scene.settings};
    c.settings.material.E = 1e9;
    c.settings.material.damping = 10.0;  // 1/s: 100 overdamps its slow first modes (on 2,019 points still creeping after 12 s); 10 settles in the run
    c.settings.material.model = sim::MaterialModel::StVK;  // CalculiX's material under NLGEOM
    c.settings.drag = false;
    ctx.quick = false;
    const report::OrganReference ref = costOnly || noCalculix ? report::OrganReference{} : report::organReference(ctx, c);
    const auto [tail, head] = extremes(raptor);
    std::vector<glm::dvec3> full;
    for (const std::size_t n : points) {
      if (costOnly) {
        const Cost cost = frameCost(raptor, scene.settings, n, "raptor.json", frames);
        emit("raptor", raptor.position.size(), n, cost, NAN, NAN, NAN, NAN, 0, "(cost only)");
        continue;
      }
      const report::OrganRun r = report::settleOrgan(c, c.settings, ref.solved ? report::watchedVertex(c, ref) : tail, n);
      if (n == 0) full = r.displacement;
      const auto rel = [&](std::uint32_t v) {
        return full.empty() ? NAN : 100.0 * (glm::length(r.displacement[v]) - glm::length(full[v])) / glm::length(full[v]);
      };
      const report::OrganError e = ref.solved ? report::organError(ref, r.displacement) : report::OrganError{NAN, NAN, NAN};
      const Cost cost = frameCost(raptor, scene.settings, n, "raptor.json", frames);
      std::string words = ref.solved ? "max|u| " + report::signedPercent(e.maxUErrorPct) + ", L2 " + report::fixed(e.l2, 3) +
                                           " vs C3D10; "
                                     : "";
      words += n == 0 ? "the reference of the head and tail columns"
                      : "head " + report::signedPercent(rel(head)) + ", tail " + report::signedPercent(rel(tail)) + " vs all";
      emit("raptor", raptor.position.size(), n, cost, e.maxUErrorPct, e.l2, n == 0 ? NAN : rel(head), n == 0 ? NAN : rel(tail),
           r.invertedTets,
           words + (r.converged ? "" : ", not settled"));
    }
  }
  csv.close();
  sweep.plotted = plotIfAny(ctx.outdir);
  return sweep;
}

namespace {

const bool registered = add("resolution", "the simulation-points knob: static error and ms per frame per point count",
                            &benchResolution);

}  // namespace
}  // namespace mfem::bench
