#include "app/headless.h"

#include "app/export_state.h"
#include "app/orbit_camera.h"
#include "app/screenshot.h"
#include "app/session.h"
#include "app/summary.h"
#include "app/viewer.h"
#include "gl/headless_context.h"

#include <memory>

namespace mfem::app {
namespace {

void runFrames(Simulation& simulation, const sim::Settings& settings, int frames, std::ostream& log) {
  for (int frame = 1; frame <= frames; ++frame) {
    simulation.step(settings);
    const double t = frame * settings.dt;
    if (crossesSecond(t - settings.dt, t))  // explicit readback on the GPU backend, once a second
      log << summaryLine(t, frame, simulation.substepsPerFrame(), simulation.summary()) << '\n';
  }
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
  Session session{std::move(input), nullptr, nullptr};
  const sim::Settings& settings = session.input.scene.settings;
  session.simulation = makeSimulation(options.backend, session.input.mesh, settings);
  log << session.input.source.string() << ": " << session.input.mesh.position.size() << " points, "
      << session.input.mesh.tets.size() << " tets, backend " << session.simulation->backendName() << ", "
      << session.simulation->substepsPerFrame() << " substeps per frame\n";

  runFrames(*session.simulation, settings, options.frames.value_or(kDefaultHeadlessFrames), log);
  if (!options.exports.empty()) {
    const std::vector<glm::dvec3> x = session.simulation->readPositions();
    for (const auto& file : options.exports) {
      exportState(file, session.input.mesh, x, settings);
      log << "wrote " << file.string() << '\n';
    }
  }
  if (options.screenshot) {
    screenshot(options, session);
    log << "wrote " << options.screenshot->string() << '\n';
  }
}

}  // namespace mfem::app
