#include "app/viewer.h"

#include "app/export_state.h"
#include "app/screenshot.h"

#include <algorithm>

namespace mfem::app {

render::Mode toRenderMode(RenderMode mode) {
  switch (mode) {
    case RenderMode::Volume: return render::Mode::Volume;
    case RenderMode::Surface: return render::Mode::Surface;
    case RenderMode::Wireframe: return render::Mode::Wireframe;
    case RenderMode::Points: return render::Mode::Points;
  }
  return render::Mode::Volume;
}

ViewerState initialState(const Session& session, const Options& options) {
  ViewerState state;
  state.settings = session.input.scene.settings;
  state.maxSubstepsPerFrame = options.maxSubsteps.value_or(kViewerMaxSubsteps);
  state.render.mode = toRenderMode(options.render);
  state.render.background = {0.12f, 0.13f, 0.16f, 1.0f};
  state.render.simulationRange = {0.0f, float(1e-3 * state.settings.material.E)};  // SED at ~3 % strain
  state.transferPoints = presetPoints(render::TransferPreset::Tissue);
  // About kOpticalDepth units of optical depth across the body, whatever its size.
  constexpr float kOpticalDepth = 6.0f;
  const auto [lo, hi] = sceneBounds(session);
  state.render.opacityScale = kOpticalDepth / std::max(glm::length(hi - lo), 1e-6f);
  state.scalar = session.renderer->hasDatasetScalar() ? ScalarChoice::Dataset : ScalarChoice::Distance;
  return state;
}

bool applyCommands(const Commands& c, ViewerState& state, OrbitCamera& camera, const Session& session) {
  if (c.togglePause) state.paused = !state.paused;
  if (c.singleStep) state.singleStep = true;
  if (c.reset) state.reset = true;
  if (c.screenshot) state.screenshot = true;
  if (c.fit) {
    const auto [lo, hi] = sceneBounds(session);
    camera.fit(lo, hi);
  }
  return !c.quit;
}

namespace {

void replaceSession(ViewerState& state, Session& session, OrbitCamera& camera, const Options& options,
                    const std::filesystem::path& file, const std::vector<std::string>& overrides) {
  try {
    Session next = openSession(file, options.backend, overrides);
    session = std::move(next);
    const ViewerState fresh = initialState(session, options);
    state.settings = fresh.settings;
    state.scalar = fresh.scalar;
    const auto [lo, hi] = sceneBounds(session);
    camera.fit(lo, hi);
    state.message = "opened " + file.string();
  } catch (const std::exception& e) {
    state.message = e.what();
  }
}

void saveRequested(ViewerState& state, const Session& session) {
  try {
    sim::Scene scene{session.input.scene.mesh, state.settings};
    sim::saveScene(*state.saveScene, scene, state.overwriteConfirmed);
    state.message = "saved " + state.saveScene->string();
  } catch (const std::exception& e) {
    state.message = e.what();
  }
}

void exportRequested(ViewerState& state, Session& session) {
  try {  // the user asked for the state: one explicit readback
    exportState(*state.exportFile, session.input.mesh, session.simulation->readPositions(), state.settings);
    state.message = "wrote " + state.exportFile->string();
  } catch (const std::exception& e) {
    state.message = e.what();
  }
}

}  // namespace

void handleRequests(ViewerState& state, Session& session, OrbitCamera& camera, const Options& options) {
  if (state.open) replaceSession(state, session, camera, options, *state.open, {});
  if (state.reload) replaceSession(state, session, camera, options, session.input.source, options.overrides);
  if (state.reset) session.simulation->reset();
  if (state.saveScene) saveRequested(state, session);
  if (state.exportFile) exportRequested(state, session);
  state.open.reset();
  state.saveScene.reset();
  state.exportFile.reset();
  state.reload = state.reset = false;
}

void updateStats(ViewerStats& stats, Session& session, FrameTimer& simulationTimer, const ViewerState& state) {
  const Simulation& sim = *session.simulation;
  stats.file = session.input.source;
  stats.meshFile = session.input.scene.mesh;
  stats.points = sim.pointCount();
  stats.tets = session.input.mesh.tets.size();
  stats.backend = sim.backendName();
  const sim::SubstepPlan plan = sim.substepPlan(state.maxSubstepsPerFrame);
  stats.substeps = plan.count;
  stats.requiredSubsteps = plan.required;
  stats.simulatedFraction = plan.simulatedFraction();
  stats.simulationMs = simulationTimer.lastMs();
  const render::FrameTimings& t = session.renderer->timings();
  stats.renderMs = t.valid ? std::optional<double>(t.totalMs()) : std::nullopt;
  if (stats.simulationMs && stats.renderMs) stats.frameMs.push_back(float(*stats.simulationMs + *stats.renderMs));
  while (stats.frameMs.size() > kHistoryFrames) stats.frameMs.pop_front();
  stats.watchdogEvents = sim.watchdogEvents();
  if (const auto inverted = sim.invertedTets()) stats.invertedTets = inverted;
  stats.watchdogCause = sim.watchdogCause();
  stats.hasDatasetScalar = session.renderer->hasDatasetScalar();
}

void takeScreenshot(ViewerState& state, glm::ivec2 size, const std::filesystem::path& file) {
  try {
    saveWindowScreenshot(file, size);
    state.message = "wrote " + file.string();
  } catch (const std::exception& e) {
    state.message = e.what();
  }
  state.screenshot = false;
}

}  // namespace mfem::app
