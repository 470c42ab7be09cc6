// meshless-bench gpu OUTDIR [--quick] [--tests FILE]: the GPU evidence in one run, on whatever GL
// device the headless context finds (MFEM_EGL_PLATFORM=device on a GPU without a display). Writes
// OUTDIR/REPORT.md and one CSV per table, printing progress on stderr:
//   device   GL vendor / renderer / version, measured buffer-copy bandwidth, nominal peak if known;
//   frame    the viewer's frame, headless: automatic substeps + HAPT at 1024^2 for the liver, spx
//            dropping and the raptor (GL_TIME_ELAPSED per pass, wall time with glFinish per frame);
//   render   HAPT alone at 1024^2 and 2048^2;
//   scaling  lattice beams 256 .. 1,000,188 points: substeps/s, points/s, bytes per substep,
//            effective bandwidth and the bandwidth floor;
//   paper    the paper's 176-point beam per frame, meshless GPU against the corotated FEM on the CPU;
//   readback the frame-loop readback counter's verdict, from the GL test log of scripts/gpu-evidence.sh.
// Benchmarks wait for their queries and call glFinish; the viewer never does.
#include "bench/registry.h"
#include "bench/render_timing.h"
#include "bench/report_common.h"
#include "bench/report_gpu.h"
#include "bench/report_table.h"
#include "bench/sim_timing.h"

#include "app/orbit_camera.h"
#include "app/session.h"
#include "app/viewer.h"
#include "gl/debug.h"
#include "gl/headless_context.h"
#include "mesh/load_mesh.h"
#include "mesh/shared_data.h"
#include "render/mesh_features.h"
#include "render/offscreen.h"
#include "sim/fem/corotated_fem.h"

#include <chrono>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

namespace mfem::bench {
namespace {

namespace fs = std::filesystem;
using report::num;
using report::rounded;
using Clock = std::chrono::steady_clock;

void progress(const std::string& line) { std::fprintf(stderr, "[gpu] %s\n", line.c_str()), std::fflush(stderr); }

double msSince(Clock::time_point t0) { return std::chrono::duration<double, std::milli>(Clock::now() - t0).count(); }

std::string glString(GLenum name) {
  const auto* s = reinterpret_cast<const char*>(glGetString(name));
  return s ? s : "?";
}

struct Device {
  std::string vendor, renderer, version;
  // A software rasteriser (llvmpipe) runs transform feedback inside the draw call, outside what
  // GL_TIME_ELAPSED brackets: its queries read ~0. There the tables use wall time with glFinish.
  bool software = false;
  double copyGBs = 0.0;     // measured: bytes read + written by glCopyNamedBufferSubData per second
  double nominalGBs = 0.0;  // the vendor's peak memory bandwidth when the renderer is one we know, else 0
  double peakGBs() const { return nominalGBs > 0.0 ? nominalGBs : copyGBs; }
};

// Vendor figures (HBM peak): H200 4.8 TB/s; H100 SXM 3.35 TB/s; H100 PCIe 2.0 TB/s.
double nominalBandwidth(const std::string& renderer) {
  if (renderer.find("H200") != std::string::npos) return 4800.0;
  if (renderer.find("H100") != std::string::npos) return renderer.find("PCIe") != std::string::npos ? 2000.0 : 3350.0;
  return 0.0;
}

Device describeDevice(bool quick) {
  Device d{glString(GL_VENDOR), glString(GL_RENDERER), glString(GL_VERSION), report::gpuIsSoftware(), 0.0, 0.0};
  d.nominalGBs = nominalBandwidth(d.renderer);
  const GLsizeiptr bytes = GLsizeiptr(quick ? 32 : 512) << 20;
  const gl::Buffer a(bytes, nullptr), b(bytes, nullptr);
  glCopyNamedBufferSubData(a.id(), b.id(), 0, 0, bytes);  // warm-up: first touch of both
  glFinish();
  gl::Query q(GL_TIME_ELAPSED);
  constexpr int kCopies = 5;
  const auto t0 = Clock::now();
  glBeginQuery(GL_TIME_ELAPSED, q.id());
  for (int i = 0; i < kCopies; ++i) glCopyNamedBufferSubData(i % 2 ? b.id() : a.id(), i % 2 ? a.id() : b.id(), 0, 0, bytes);
  glEndQuery(GL_TIME_ELAPSED);
  glFinish();
  const double wallNs = 1e6 * msSince(t0);
  GLuint64 ns = 0;
  glGetQueryObjectui64v(q.id(), GL_QUERY_RESULT, &ns);
  d.copyGBs = 2.0 * double(bytes) * kCopies / std::max(d.software ? wallNs : double(ns), 1.0);  // bytes / ns = GB/s
  return d;
}

double queryMs(const gl::Query& q) {
  GLuint64 ns = 0;
  glGetQueryObjectui64v(q.id(), GL_QUERY_RESULT, &ns);
  return 1e-6 * double(ns);
}

struct FrameRow {
  std::string scene;
  std::size_t points = 0, tets = 0;
  int substeps = 0;
  double simMs = 0, keysMs = 0, sortMs = 0, drawMs = 0, wallMs = 0;
  double gpuMs() const { return simMs + keysMs + sortMs + drawMs; }
  double targetFps = 0;
};

// The viewer's frame as the window loop runs it (simulateFrame + drawFrame), GPU backend, exact
// automatic substeps, into a size x size offscreen target.
FrameRow timeViewerFrames(const Device& device, const std::string& name, const fs::path& scene, int size, int warmup,
                          int frames, double targetFps) {
  app::Session session = app::openSession(scene, app::Backend::Gpu, {});
  const app::ViewerState state = app::initialState(session, app::Options{});
  app::OrbitCamera camera;
  app::InputController input(camera);
  const auto [lo, hi] = app::sceneBounds(session);
  camera.fit(lo, hi);
  input.setViewport({size, size});
  const render::OffscreenTarget target(size, size);
  target.bind();  // every draw, transform feedback included, needs a complete framebuffer
  FrameRow r{name, session.input.mesh.position.size(), session.input.mesh.tets.size()};
  r.targetFps = targetFps;
  gl::Query simQuery(GL_TIME_ELAPSED);
  for (int f = -warmup; f < frames; ++f) {
    const auto t0 = Clock::now();
    glBeginQuery(GL_TIME_ELAPSED, simQuery.id());
    app::simulateFrame(*session.simulation, state.settings, 0, input, true);
    glEndQuery(GL_TIME_ELAPSED);
    if (device.software) glFinish();  // so the wall clock separates simulation from rendering
    const double simWall = msSince(t0);
    target.bind();
    app::drawFrame(session, camera.camera({size, size}), state);
    glFinish();
    const double wall = msSince(t0);
    session.renderer->collectTimings();
    if (f < 0) continue;
    const render::FrameTimings& t = session.renderer->timings();
    r.simMs += (device.software ? simWall : queryMs(simQuery)) / frames;
    r.keysMs += t.keysMs / frames;
    r.sortMs += t.sortMs / frames;
    r.drawMs += t.drawMs / frames;
    r.wallMs += wall / frames;
  }
  r.substeps = session.simulation->substepsPerFrame();
  return r;
}

struct RenderRow {
  std::string mesh;
  int size = 0;
  RenderAverages volume, fill;
};

struct ScalingRow {
  std::size_t points = 0, pairs = 0;
  GpuResult gpu;
};

struct PaperBeamRow {
  std::size_t points = 0;
  int substeps = 0;
  double meshlessGpuMs = 0, meshlessWallMs = 0, femMs = 0;
};

PaperBeamRow paperBeam(const Device& device, int frames) {
  const fs::path scene = fs::path(MFEM_DATA_DIR) / "scenes" / "beam.json";
  app::Session session = app::openSession(scene, app::Backend::Gpu, {});
  const app::ViewerState state = app::initialState(session, app::Options{});
  app::OrbitCamera camera;
  app::InputController input(camera);
  PaperBeamRow r;
  gl::Query q(GL_TIME_ELAPSED);
  for (int f = -3; f < frames; ++f) {
    const auto t0 = Clock::now();
    glBeginQuery(GL_TIME_ELAPSED, q.id());
    app::simulateFrame(*session.simulation, state.settings, 0, input, true);
    glEndQuery(GL_TIME_ELAPSED);
    glFinish();
    const double wall = msSince(t0);
    if (f < 0) continue;
    r.meshlessGpuMs += (device.software ? wall : queryMs(q)) / frames;
    r.meshlessWallMs += wall / frames;
  }
  r.substeps = session.simulation->substepsPerFrame();
  r.points = session.input.mesh.position.size();
  // The corotated FEM on the same mesh, material and clamp, backward Euler at the frame step.
  const sim::Settings& s = state.settings;
  fem::CorotatedFem fem(session.input.mesh, report::femMaterial(s.material),
                        report::fixedIndices(report::fixedFlags(session.input.mesh, s)), s.gravity);
  fem.step(s.dt, fem::Integrator::BackwardEuler);  // warm-up
  const auto t0 = Clock::now();
  for (int f = 0; f < frames; ++f) fem.step(s.dt, fem::Integrator::BackwardEuler);
  r.femMs = msSince(t0) / frames;
  return r;
}

// The GL test log's verdict on the frame loop's readback counter (scripts/gpu-evidence.sh runs the
// GL test labels first and passes their log).
std::string readbackVerdict(const fs::path& log) {
  if (log.empty()) return "not checked (no --tests log given; `scripts/gpu-evidence.sh` passes one)";
  std::ifstream in(log);
  if (!in) return "not checked (" + log.string() + " unreadable)";
  std::string line, verdict = "not found in the test log", summary;
  while (std::getline(in, line)) {
    if (line.find("ScriptedDrag.GrabbedPointFollowsTheCursorWithoutReadback/gpu") != std::string::npos)
      verdict = line.find("Passed") != std::string::npos ? "**0 calls** (the counting test passed)"
                                                         : "**the counting test did not pass**: `" + line + "`";
    if (line.find("tests passed") != std::string::npos) summary = line;
  }
  return verdict + (summary.empty() ? "" : "; GL test labels: " + summary);
}

std::string fps(double ms) { return ms > 0 ? num(1000.0 / ms, 4) : "-"; }

// frame.csv and its Markdown table: milliseconds to 4 digits in the CSV, 3 in the table.
report::Table framesTable(const std::vector<FrameRow>& rows) {
  using report::Align;
  report::Table t({{"scene"}, {"points", Align::Right}, {"tets", Align::Right},
                   {"substeps_per_frame", "substeps / frame", Align::Right}, {"sim_ms", "sim ms", Align::Right},
                   {"keys_ms", "keys ms", Align::Right}, {"sort_ms", "sort ms", Align::Right}, {"draw_ms", "draw ms", Align::Right},
                   {"gpu_ms", "GPU ms", Align::Right}, {"wall_ms", "wall ms", Align::Right},
                   {"fps_wall", "fps (wall)", Align::Right}, {"fps_gpu", "fps (GPU)", Align::Right},
                   {"target_fps", "target fps", Align::Right}});
  for (const auto& r : rows)
    t.add({r.scene, r.points, r.tets, r.substeps, rounded(r.simMs, 3), rounded(r.keysMs, 3), rounded(r.sortMs, 3),
           rounded(r.drawMs, 3), rounded(r.gpuMs(), 3), rounded(r.wallMs, 3), fps(r.wallMs), fps(r.gpuMs()), r.targetFps});
  return t;
}

// render.csv and its Markdown table.
report::Table rendersTable(const std::vector<RenderRow>& rows) {
  using report::Align;
  report::Table t({{"mesh"}, {"size", Align::Right}, {"keys_ms", "keys ms", Align::Right}, {"sort_ms", "sort ms", Align::Right},
                   {"draw_ms", "draw ms", Align::Right}, {"total_ms", "total ms", Align::Right},
                   {"fill_draw_ms", "fill-shader draw ms", Align::Right}, {"wall_ms", "wall ms", Align::Right}});
  for (const auto& r : rows)
    t.add({r.mesh, r.size, rounded(r.volume.keys, 3), rounded(r.volume.sort, 3), rounded(r.volume.draw, 3),
           rounded(r.volume.total(), 3), rounded(r.fill.draw, 3), rounded(r.volume.wall, 3)});
  return t;
}

// scaling.csv and its Markdown table. The derived columns read ms per substep from the GL timer on
// hardware and from the wall clock on a software rasteriser.
report::Table scalingsTable(const std::vector<ScalingRow>& rows, const Device& device) {
  using report::Align;
  report::Table t({{"points", Align::Right}, {"pairs", Align::Right}, {"ms_per_substep_gl", "ms / substep (GL)", Align::Right},
                   {"ms_per_substep_wall", "ms (wall)", Align::Right}, {"substeps_per_s", "substeps / s", Align::Right},
                   {"points_per_s", "points / s", Align::Right}, {"bytes_per_substep", "bytes / substep", Align::Right},
                   {"effective_gb_s", "effective GB/s", Align::Right}, {"floor_ms", "floor ms", Align::Right},
                   {"over_floor", "x floor", Align::Right}});
  for (const auto& r : rows) {
    const double ms = device.software ? r.gpu.wallMsPerSubstep : r.gpu.msPerSubstep;
    const double floorMs = r.gpu.bytesPerSubstep / (device.peakGBs() * 1e9) * 1e3;
    t.add({r.points, r.pairs, rounded(r.gpu.msPerSubstep, 3), rounded(r.gpu.wallMsPerSubstep, 3), rounded(1e3 / ms, 3),
           rounded(double(r.points) * 1e3 / ms, 3), rounded(r.gpu.bytesPerSubstep, 3),
           rounded(r.gpu.bytesPerSubstep / (1e-3 * ms) / 1e9, 3), rounded(floorMs, 3), rounded(ms / floorMs, 3)});
  }
  return t;
}

int usage() {
  std::fprintf(stderr, "usage: meshless-bench gpu OUTDIR [--quick] [--tests CTEST_LOG]\n");
  return 2;
}

int benchGpu(const std::vector<std::string>& args) {
  fs::path out, testsLog;
  bool quick = false;
  for (std::size_t i = 0; i < args.size(); ++i) {
    if (args[i] == "--quick") quick = true;
    else if (args[i] == "--tests" && i + 1 < args.size()) testsLog = args[++i];
    else if (!args[i].empty() && args[i][0] != '-' && out.empty()) out = args[i];
    else return usage();
  }
  if (out.empty()) return usage();
  fs::create_directories(out);
  const auto start = Clock::now();
  gl::HeadlessContext context(16, 16);
  const Device device = describeDevice(quick);
  progress("device: " + device.renderer + " (" + device.vendor + ", " + device.version + "), copy " +
           num(device.copyGBs, 3) + " GB/s");

  const int frameSize = 1024, warmup = quick ? 2 : 10, frames = quick ? 5 : 100;
  const fs::path scenes = fs::path(MFEM_DATA_DIR) / "scenes";
  std::vector<FrameRow> frameRows;
  std::ostringstream skipped;
  for (const auto& [name, file, target] : {std::tuple{"liver", scenes / "liver.json", 5000.0},
                                           std::tuple{"spx (dropping)", scenes / "spx-drop.json", 2500.0},
                                           std::tuple{"raptor", scenes / "raptor.json", 1400.0}}) {
    try {
      frameRows.push_back(timeViewerFrames(device, name, file, frameSize, warmup, frames, target));
      progress("frame " + std::string(name) + ": " + num(frameRows.back().wallMs, 3) + " ms wall");
    } catch (const std::exception& e) {
      skipped << "- frame, " << name << ": skipped (" << e.what() << ")\n";
    }
  }

  std::vector<RenderRow> renderRows;
  for (const int size : {1024, 2048}) {
    const render::OffscreenTarget target(size, size);
    for (const auto& [name, file] : renderDatasets()) {
      if (!fs::exists(file)) {
        skipped << "- render, " << name << ": skipped (" << file.string() << " not found)\n";
        continue;
      }
      target.bind();
      const auto [volume, fill] = timeRestMesh(mesh::loadMesh(file), size, quick ? 3 : 50);
      const RenderRow r{name, size, volume, fill};
      renderRows.push_back(r);
      progress("render " + std::string(name) + " " + std::to_string(size) + ": " + num(r.volume.total(), 3) + " ms GPU");
    }
  }

  std::vector<ScalingRow> scaling;
  for (const int n : quick ? std::vector<int>{4, 6} : std::vector<int>{4, 6, 14, 29, 63}) {
    const mesh::TetMesh m = latticeBeam(n);
    ScalingRow r{m.position.size(), 0, gpuTiming(m, benchSettings())};
    r.pairs = r.gpu.pairs;
    scaling.push_back(r);
    // The same clock the table's derived columns read: on llvmpipe GL_TIME_ELAPSED reads tens of
    // nanoseconds for a substep the wall clock times at a fraction of a millisecond.
    progress("scaling " + std::to_string(r.points) + " points: " +
             num(device.software ? r.gpu.wallMsPerSubstep : r.gpu.msPerSubstep, 3) + " ms per substep" +
             (device.software ? " (wall clock, software GL)" : ""));
  }

  const PaperBeamRow beam = paperBeam(device, quick ? 5 : 60);
  progress("the paper's beam: meshless " + num(beam.meshlessGpuMs, 3) + " ms GPU, FEM " + num(beam.femMs, 3) + " ms");

  const report::Table frameTable = framesTable(frameRows), renderTable = rendersTable(renderRows),
                      scalingTable = scalingsTable(scaling, device);
  frameTable.writeCsv(out / "frame.csv");
  renderTable.writeCsv(out / "render.csv");
  scalingTable.writeCsv(out / "scaling.csv");
  report::Table beamTable({{"substeps_per_frame"}, {"meshless_gpu_ms"}, {"meshless_wall_ms"}, {"fem_cpu_ms"}});
  beamTable.add({beam.substeps, beam.meshlessGpuMs, beam.meshlessWallMs, beam.femMs});
  beamTable.writeCsv(out / "paper_beam.csv");

  std::ostringstream md;
  md << "# meshless-fem: GPU evidence" << (quick ? " (--quick)" : "") << "\n\n"
     << "Made by `meshless-bench gpu " << out.string() << (quick ? " --quick" : "") << "` in "
     << num(std::chrono::duration<double>(Clock::now() - start).count(), 3) << " s.\n\n"
     << "**Device.** " << device.renderer << " (vendor " << device.vendor << ", driver / GL " << device.version
     << "). Measured buffer copy (glCopyNamedBufferSubData, read + write): " << num(device.copyGBs, 3) << " GB/s; "
     << (device.nominalGBs > 0 ? "nominal peak " + num(device.nominalGBs, 4) + " GB/s (the floor below uses it)."
                               : "no nominal peak known for this renderer: the floor below uses the measured copy.")
     << (device.software ? " **Software rasteriser**: its GL_TIME_ELAPSED queries do not bracket transform feedback "
                           "(it runs inside the draw call), so every simulation figure and derived column below is "
                           "wall time with glFinish; these numbers say how the GPU code path runs on 2 CPU cores, "
                           "not what a GPU does."
                         : "")
     << "\n\n## Viewer frame, headless (automatic substeps + HAPT at " << frameSize << "^2)\n\n"
     << "GPU backend, the scene's settings, no cap on substeps; " << frames << " frames after " << warmup
     << " warm-up frames, glFinish after each (the viewer never waits). GPU ms = simulation (GL_TIME_ELAPSED around "
        "the frame's substeps) + keys + sort + draw (the renderer's queries).\n\n"
     << frameTable.markdown();
  md << "\n## Render only (HAPT of the rest mesh)\n\n" << renderTable.markdown();
  md << "\n## Simulation scaling (lattice beams, E = " << report::modulus(benchSettings().material.E)
     << ", nu = " << num(benchSettings().material.nu) << ", clamped)\n\n"
     << "One substep = STRAIN + FORCE. Bytes per substep count every texel fetch and captured output once "
        "(GpuSolver::bytesPerSubstep, caches ignored); the floor is those bytes at the peak bandwidth above. Target: "
        "the 1M-point substep within 3x of its floor. On a software rasteriser the derived columns read the wall "
        "clock: there (llvmpipe) GL_TIME_ELAPSED reads tens of nanoseconds for a substep, so it does not time the "
        "transform-feedback work and its GL column is not a measurement of it.\n\n"
     << scalingTable.markdown();
  md << "\n## The paper's " << beam.points << "-point beam, per 1/60 s frame\n\n"
     << "`data/scenes/beam.json`: meshless on the GPU at " << beam.substeps << " automatic substeps per frame: "
     << num(beam.meshlessGpuMs, 3) << (device.software ? " ms (wall, software GL; " : " ms GPU (") << num(beam.meshlessWallMs, 3) << " ms wall); the corotated FEM "
        "(backward Euler at the frame step, one Newton step, CG, one CPU thread) on the same mesh: "
     << num(beam.femMs, 3) << " ms. Meshless / FEM = " << num(beam.meshlessGpuMs / beam.femMs, 3)
     << " (the paper reports 1.25 ms against 40 ms = 0.031).\n\n"
     << "## Readback per frame\n\nGL calls that read GPU memory back during the viewer's frame loop: "
     << readbackVerdict(testsLog) << ".\n\n"
     << skipped.str() << (skipped.str().empty() ? "" : "\n")
     << "Data: `frame.csv`, `render.csv`, `scaling.csv`, `paper_beam.csv`.\n";
  std::ofstream(out / "REPORT.md") << md.str();
  progress("wrote " + (out / "REPORT.md").string());
  return 0;
}

const bool registered = add("gpu", "OUTDIR [--quick] [--tests LOG]: the GPU evidence (frame, render, scaling, the paper's beam)", &benchGpu);

}  // namespace
}  // namespace mfem::bench
