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
    case RenderMode::VolumeSurface: return render::Mode::VolumeSurface;
  }
  return render::Mode::Volume;
}

namespace {

RenderMode renderModeFrom(const std::string& name) {
  return parseRenderMode(name).value_or(RenderMode::Volume);  // the scene parser checked the name
}

ScalarChoice scalarFrom(const std::string& name, bool hasDataset) {
  return scalarFromName(name).value_or(hasDataset ? ScalarChoice::Dataset : ScalarChoice::Distance);  // auto
}

}  // namespace

ViewerState initialState(const Session& session, const Options& options) {
  const sim::ViewDefaults& view = session.input.scene.view;
  ViewerState state;
  state.settings = session.input.scene.settings;
  state.simulationPoints = int(session.input.scene.simulation.points);
  state.maxSubstepsPerFrame = options.maxSubsteps.value_or(kViewerMaxSubsteps);
  state.render.mode = toRenderMode(options.render.value_or(renderModeFrom(view.mode)));
  state.render.background = glm::vec4(glm::vec3(view.background), 1.0f);
  state.render.simulationRange = {0.0f, float(1e-3 * state.settings.material.E)};  // SED at ~3 % strain
  state.render.autoRange = view.autoRange;  // stress colours span what the body holds now (GPU reduction)
  if (view.scalarMax > 0.0) state.render.simulationRange.y = float(view.scalarMax);
  state.render.lighting.ambient = float(view.shading.x);
  state.render.lighting.diffuse = float(view.shading.y);
  state.render.lighting.specular = float(view.shading.z);
  state.render.lighting.shininess = float(view.shading.w);
  state.render.overlayColour = glm::vec4(view.overlayColour);
  chooseScalar(state, scalarFrom(view.scalar, session.renderer->hasDatasetScalar()));
  for (int p = 0; p < render::kTransferPresetCount; ++p)
    if (view.transfer == render::presetName(render::TransferPreset(p))) {
      state.transferPreset = p;
      state.transferPoints = presetPoints(render::TransferPreset(p));
    }
  if (!view.transferPoints.empty()) {
    state.transferPoints.clear();
    for (const auto& p : view.transferPoints)
      state.transferPoints.push_back({float(p[0]), glm::vec4(float(p[1]), float(p[2]), float(p[3]), float(p[4]))});
  }
  state.opticalDepth = float(view.opticalDepth);
  state.meanChord = session.renderer->meanChord();
  state.render.lighting.enabled = view.lighting;
  applyRenderChoices(state);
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

// A newly opened file brings its own rendering defaults; a reload keeps the panels' choices (only
// the body's mean chord is taken anew) unless the file's render object itself changed.
void replaceSession(ViewerState& state, Session& session, OrbitCamera& camera, const Options& options,
                    const std::filesystem::path& file, const std::vector<std::string>& overrides, bool keepView) {
  try {
    Session next = openSession(file, options.backend, overrides);
    keepView = keepView && next.input.scene.view == session.input.scene.view;
    session = std::move(next);
    const ViewerState fresh = initialState(session, options);
    state.settings = fresh.settings;
    state.meanChord = fresh.meanChord;
    if (!keepView) {
      state.render = fresh.render;
      state.scalar = fresh.scalar;
      state.transferPreset = fresh.transferPreset;
      state.transferPoints = fresh.transferPoints;
      state.opticalDepth = fresh.opticalDepth;
    }
    const auto [lo, hi] = sceneBounds(session);
    camera.fit(lo, hi);
    state.message = "opened " + file.string();
  } catch (const std::exception& e) {
    state.message = e.what();
  }
}

void saveRequested(ViewerState& state, const Session& session) {
  try {
    sim::Scene scene{session.input.scene.mesh, state.settings, viewDefaults(state), session.input.scene.simulation};
    sim::saveScene(*state.saveScene, scene, state.overwriteConfirmed);
    state.message = "saved " + state.saveScene->string();
  } catch (const std::exception& e) {
    state.message = e.what();
  }
}

void exportRequested(ViewerState& state, Session& session) {
  try {  // the user asked for the state: one explicit readback
    const std::vector<glm::dvec3> x = session.simulation->readPositions();
    exportState(*state.exportFile, session.input.mesh, x, session.simulation->readPointFields(x));
    state.message = "wrote " + state.exportFile->string();
  } catch (const std::exception& e) {
    state.message = e.what();
  }
}

// The panel's new simulation points: a fresh simulation from rest with the current settings. A
// failure (too few points, TetGen) keeps the running one and says why.
void resampleRequested(ViewerState& state, Session& session, const Options& options) {
  try {
    session.simulation = makeSimulation(options.backend, session.input.mesh, state.settings, *state.resample,
                                        session.input.source.string());
    session.input.scene.simulation = *state.resample;
    state.message = "simulating " + std::to_string(session.simulation->pointCount()) + " points";
  } catch (const std::exception& e) {
    state.message = e.what();
  }
}

}  // namespace

void handleRequests(ViewerState& state, Session& session, OrbitCamera& camera, const Options& options) {
  if (state.open) replaceSession(state, session, camera, options, *state.open, {}, false);
  if (state.reload) replaceSession(state, session, camera, options, session.input.source, options.overrides, true);
  if (state.reset) session.simulation->reset();
  if (state.resample) resampleRequested(state, session, options);
  if (state.saveScene) saveRequested(state, session);
  if (state.exportFile) exportRequested(state, session);
  state.open.reset();
  state.saveScene.reset();
  state.exportFile.reset();
  state.resample.reset();
  state.reload = state.reset = false;
}

void updateStats(ViewerStats& stats, Session& session, FrameTimer& simulationTimer, const ViewerState& state) {
  const Simulation& sim = *session.simulation;
  stats.file = session.input.source;
  stats.meshFile = session.input.scene.mesh;
  stats.points = sim.pointCount();
  stats.renderVertices = sim.renderVertexCount();
  stats.stabilizationScale = sim.stabilizationScale();
  stats.shellPoints = sim.shellPoints();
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
  stats.datasetRange = session.renderer->datasetRange();
  stats.shownRange = session.renderer->shownRange();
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
