#include "app/headless.h"

#include "app/export_state.h"
#include "app/simulation.h"
#include "app/summary.h"
#include "gl/headless_context.h"

#include <memory>

namespace mfem::app {

void runHeadless(const Options& options, const Input& input, std::ostream& log) {
  const bool needGl = options.backend == Backend::Gpu || options.screenshot.has_value();
  std::unique_ptr<gl::HeadlessContext> context;
  if (needGl) context = std::make_unique<gl::HeadlessContext>(options.width, options.height);
  const sim::Settings& settings = input.scene.settings;
  auto simulation = makeSimulation(options.backend, input.mesh, settings);
  log << input.source.string() << ": " << input.mesh.position.size() << " points, " << input.mesh.tets.size()
      << " tets, backend " << simulation->backendName() << ", " << simulation->substepsPerFrame()
      << " substeps per frame\n";

  const int frames = options.frames.value_or(kDefaultHeadlessFrames);
  for (int frame = 1; frame <= frames; ++frame) {
    simulation->step(settings);
    const double t = frame * settings.dt;
    if (crossesSecond(t - settings.dt, t))  // explicit readback on the GPU backend, once a second
      log << summaryLine(t, frame, simulation->substepsPerFrame(), simulation->summary()) << '\n';
  }
  if (!options.exports.empty()) {
    const std::vector<glm::dvec3> x = simulation->readPositions();
    for (const auto& file : options.exports) {
      exportState(file, input.mesh, x, settings);
      log << "wrote " << file.string() << '\n';
    }
  }
  if (options.screenshot) throw std::runtime_error("--screenshot: the renderer is not built yet");
}

}  // namespace mfem::app
