#pragma once
// ViewerState: everything the panels edit, as plain data. The frame loop reads it (settings to the
// solver, render settings to the renderer) and acts on the one-shot requests after the UI ran.
// ViewerStats: what the panels display, filled by the loop. No GL objects here.
#include "render/renderer.h"
#include "sim/scene.h"
#include "sim/core/settings.h"

#include <deque>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

namespace mfem::app {

// Which per-point scalar the volume shows; Simulation* need a backend scalar buffer.
enum class ScalarChoice { Dataset, StrainEnergy, VonMises, Distance };

// The viewer's default cap on substeps per frame (ViewerState::maxSubstepsPerFrame): enough for the
// shipped scenes in real time, and few enough that a frame stays interactive in software GL (the
// cost per substep: meshless-bench sim); E near 1e10 Pa would otherwise ask for 1e4 to 1e6
// substeps per frame and freeze the window. Headless runs have no cap (--max-substeps).
inline constexpr int kViewerMaxSubsteps = 500;

struct ViewerState {
  sim::Settings settings;  // what the solver runs with, applied live every frame
  render::RenderSettings render;
  ScalarChoice scalar = ScalarChoice::Dataset;
  int transferPreset = 0;  // index into render::TransferPreset
  std::vector<render::ControlPoint> transferPoints;  // the editor's points; render.transfer is built from them
  // Opacity scaled to the body: render.opacityScale = opticalDepth / meanChord, so a body shows the
  // same overall opacity whatever its size in metres (render::meanChord of the rest mesh).
  float opticalDepth = 4.0f;
  double meanChord = 1.0;  // m
  // Interactivity cap, viewer only (not part of sim::Settings or scene files): when the CFL rule
  // needs more substeps, the frame runs this many with the stable substep dt (sim::planSubsteps),
  // i.e. slow motion instead of a frozen window, and the panels say so. <= 0: no cap.
  int maxSubstepsPerFrame = kViewerMaxSubsteps;
  bool paused = false;
  bool dragMode = false;   // mirrors InputController::dragMode

  // One-shot requests from the panels (cleared by the loop once handled).
  std::optional<std::filesystem::path> open;   // scene or mesh to open
  bool reload = false, reset = false, singleStep = false, screenshot = false;
  std::optional<std::filesystem::path> exportFile;  // .tet or .vtu
  std::optional<std::filesystem::path> saveScene;
  // The simulation points to restart on (scene key simulation; the Simulation panel's control).
  std::optional<sim::SimulationPoints> resample;
  int simulationPoints = 0;                    // the panel's field: 0 = the rendered mesh's vertices
  bool overwriteConfirmed = false;             // saveScene may replace an existing file
  std::string saveName = "my-scene";           // Scene panel text field
  std::string exportName = "export";           // Scene panel text field
  std::string message;                         // last status line (errors included)
};

struct ViewerStats {
  std::filesystem::path file, meshFile;
  std::size_t points = 0, tets = 0;  // simulation points, rendered tets
  std::size_t renderVertices = 0;    // the rendered mesh's vertices (== points unless resampled)
  double stabilizationScale = 1.0;   // the tet term's, Simulation::stabilizationScale
  std::size_t shellPoints = 0;       // Simulation::shellPoints
  std::string backend;
  int substeps = 0;             // substeps the last frame ran (the plan's count)
  int requiredSubsteps = 0;     // substeps a real-time frame needs (no cap)
  double simulatedFraction = 1.0;  // of real time the capped frame simulates, (0, 1]
  std::optional<double> simulationMs, renderMs;  // GPU timer queries (newest arrived), ms
  std::deque<float> frameMs;                     // history of simulation + rendering, ms
  std::size_t watchdogEvents = 0;
  std::optional<std::size_t> invertedTets;  // the folded-mesh meter (Simulation::invertedTets)
  std::string watchdogCause;
  bool hasDatasetScalar = false;
  glm::vec2 datasetRange{0, 1};             // raw min, max of the mesh's scalar
  std::optional<glm::vec2> shownRange;      // what autoRange mapped (Renderer::shownRange), raw
  bool needsPrecompute = false;  // kernel/support changed this frame: precompute re-ran
};

inline constexpr std::size_t kHistoryFrames = 300;  // PlotLines length: 5 s at 60 fps

// Control points sampled from a preset (the editor starts from these).
std::vector<render::ControlPoint> presetPoints(render::TransferPreset preset);
// The scene file's name of a scalar choice (sim::ViewDefaults::scalar) and back ("auto" is none).
const char* scalarName(ScalarChoice scalar);
std::optional<ScalarChoice> scalarFromName(const std::string& name);
// The preset designed for a scalar (render/transfer_function.h): dataset -> rainbow, distance ->
// tissue, strain energy and von Mises -> stress.
render::TransferPreset presetFor(ScalarChoice scalar);
// Whether the editor's points differ from its preset's (the user made their own transfer function).
bool transferEdited(const ViewerState& state);
// Sets the scalar and loads its preset into the editor, unless the user edited the points.
void chooseScalar(ViewerState& state, ScalarChoice scalar);
// What saveScene writes as the scene's "render" object: the panels' current choices.
sim::ViewDefaults viewDefaults(const ViewerState& state);
// render.transfer, render.scalar and render.opacityScale from the editor state.
void applyRenderChoices(ViewerState& state);

}  // namespace mfem::app
