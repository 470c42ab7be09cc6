#include "app/headless.h"

#include "app/export_state.h"
#include "app/mapped_simulation.h"
#include "app/orbit_camera.h"
#include "app/screenshot.h"
#include "app/session.h"
#include "app/summary.h"
#include "app/viewer.h"
#include "gl/headless_context.h"

#include <cstdio>
#include <memory>
#include <string>

namespace mfem::app {
namespace {

// The GPU watchdog's events (its counter lives on the CPU: no readback): the first one is logged
// when it is noticed, later ones as a count before each summary line.
struct WatchdogLog {
  std::size_t seen = 0, reported = 0;
  int firstFrame = 0;
  std::string firstCause;
  void update(const Simulation& simulation, int frame, std::ostream& log) {
    seen = simulation.watchdogEvents();
    if (seen == 0 || firstFrame > 0) return;
    firstFrame = frame;
    firstCause = simulation.watchdogCause();
    log << "watchdog: restored the state (" << firstCause << "), noticed at frame " << frame << '\n';
    reported = 1;
  }
  void report(const Simulation& simulation, std::ostream& log) {
    if (seen <= reported) return;
    log << "watchdog: " << seen << " restore(s) so far, last cause: " << simulation.watchdogCause() << '\n';
    reported = seen;
  }
};

std::string timeText(double t) {
  char text[32];
  std::snprintf(text, sizeof text, "%.3f", t);
  return text;
}

void runFrames(Simulation& simulation, const sim::Settings& settings, int frames, int maxSubsteps, std::ostream& log) {
  WatchdogLog watchdog;
  for (int frame = 1; frame <= frames; ++frame) {
    simulation.step(settings, maxSubsteps);
    const double t = frame * settings.dt;
    if (const std::string problem = simulation.stateProblem(); !problem.empty())
      throw RunFailure("non-finite state at frame " + std::to_string(frame) + " (t=" + timeText(t) + " s): " + problem);
    watchdog.update(simulation, frame, log);
    if (crossesSecond(t - settings.dt, t)) {  // explicit readback on the GPU backend, once a second
      const Summary summary = simulation.summary();  // after the watchdog's check of this frame
      watchdog.update(simulation, frame, log);
      watchdog.report(simulation, log);
      log << summaryLine(t, frame, simulation.substepPlan(maxSubsteps).count, summary) << '\n';
    }
  }
  simulation.settleWatchdog();
  watchdog.update(simulation, frames, log);
  watchdog.report(simulation, log);
  if (watchdog.seen > 0)
    throw RunFailure("watchdog restored the state " + std::to_string(watchdog.seen) + " time(s), first noticed at frame " +
                     std::to_string(watchdog.firstFrame) + ": " + watchdog.firstCause);
}

void screenshot(const Options& options, Session& session) {
  session.renderer = std::make_unique<render::Renderer>(session.input.mesh);
  const render::OffscreenTarget target(options.width, options.height);
  target.bind();
  OrbitCamera camera;
  const auto [lo, hi] = sceneBounds(session);
  camera.fit(lo, hi);
  const ViewerState state = initialState(session, options);
  drawFrame(session, camera.camera({options.width, options.height}), state);
  saveOffscreenScreenshot(*options.screenshot, target);
}

}  // namespace

void runHeadless(const Options& options, Input input, std::ostream& log) {
  const bool needGl = options.backend == Backend::Gpu || options.screenshot.has_value();
  std::unique_ptr<gl::HeadlessContext> context;
  if (needGl) context = std::make_unique<gl::HeadlessContext>(options.width, options.height);
  Session session{std::move(input), nullptr, nullptr, nullptr};
  const sim::Settings& settings = session.input.scene.settings;
  session.simulation = makeSimulation(options.backend, session.input.mesh, settings, session.input.scene.simulation,
                                      session.input.source.string());
  const int maxSubsteps = options.maxSubsteps.value_or(0);
  const sim::SubstepPlan plan = session.simulation->substepPlan(maxSubsteps);
  log << session.input.source.string() << ": " << session.input.mesh.position.size() << " points, "
      << session.input.mesh.tets.size() << " tets, ";
  if (!session.input.scene.simulation.empty()) {
    log << "simulated on " << session.simulation->pointCount() << " points, ";
    if (const double scale = session.simulation->stabilizationScale(); scale < 1.0) {
      char text[64];
      std::snprintf(text, sizeof text, "tet term at c x %.3f (points coarser than the mesh), ", scale);
      log << text;
    }
  }
  if (const std::size_t shell = session.simulation->shellPoints(); shell > 0 && settings.material.stabilization > 0.0)
    log << "shell penalty on " << shell << " of " << session.simulation->pointCount() << " points (one tet thick), ";
  log << "backend " << session.simulation->backendName() << ", " << plan.required << " substeps per frame";
  if (plan.count < plan.required)
    log << ", capped at " << plan.count << " (--max-substeps): slow motion, simulated " << 100.0 * plan.simulatedFraction()
        << "% of real time";
  log << '\n';

  runFrames(*session.simulation, settings, options.frames.value_or(kDefaultHeadlessFrames), maxSubsteps, log);
  if (!options.exports.empty()) {
    const std::vector<glm::dvec3> x = session.simulation->readPositions();
    const PointFields fields = session.simulation->readPointFields(x);
    for (const auto& file : options.exports) {
      exportState(file, session.input.mesh, x, fields);
      log << "wrote " << file.string() << '\n';
    }
  }
  if (!options.simulationExports.empty()) {  // the simulation points themselves (explicit readback, once)
    auto* mapped = dynamic_cast<MappedSimulation*>(session.simulation.get());
    Simulation& sim = mapped ? mapped->inner() : *session.simulation;
    const mesh::TetMesh& points = mapped ? mapped->simulationMesh() : session.input.mesh;
    const std::vector<glm::dvec3> x = sim.readPositions();
    const PointFields fields = sim.readPointFields(x);
    for (const auto& file : options.simulationExports) {
      exportState(file, points, x, fields);
      log << "wrote " << file.string() << " (" << points.position.size() << " simulation points)\n";
    }
  }
  if (options.screenshot) {
    screenshot(options, session);
    log << "wrote " << options.screenshot->string() << '\n';
  }
}

}  // namespace mfem::app
