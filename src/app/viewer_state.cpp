#include "app/viewer_state.h"

#include "app/options.h"
#include "app/viewer.h"

#include <algorithm>
#include <utility>

namespace mfem::app {

std::vector<render::ControlPoint> presetPoints(render::TransferPreset preset) {
  constexpr int kPoints = 6;  // few enough to edit by hand, enough to follow every preset's shape
  const render::TransferFunction tf = render::preset(preset);
  std::vector<render::ControlPoint> points;
  for (int i = 0; i < kPoints; ++i) {
    const float s = float(i) / float(kPoints - 1);
    points.push_back({s, tf.sample(s)});
  }
  return points;
}

namespace {
// The scene file's names of the scalar choices (sim::ViewDefaults::scalar), both directions.
constexpr std::pair<ScalarChoice, const char*> kScalarNames[] = {{ScalarChoice::Dataset, "dataset"},
                                                                 {ScalarChoice::StrainEnergy, "strainEnergy"},
                                                                 {ScalarChoice::VonMises, "vonMises"},
                                                                 {ScalarChoice::Distance, "distance"}};
}  // namespace

const char* scalarName(ScalarChoice scalar) {
  for (const auto& [choice, name] : kScalarNames)
    if (choice == scalar) return name;
  return "auto";
}

std::optional<ScalarChoice> scalarFromName(const std::string& name) {
  for (const auto& [choice, text] : kScalarNames)
    if (name == text) return choice;
  return std::nullopt;
}

render::TransferPreset presetFor(ScalarChoice scalar) {
  switch (scalar) {
    case ScalarChoice::Dataset: return render::TransferPreset::Rainbow;
    case ScalarChoice::Distance: return render::TransferPreset::Tissue;
    case ScalarChoice::StrainEnergy:
    case ScalarChoice::VonMises: return render::TransferPreset::Stress;
  }
  return render::TransferPreset::Tissue;
}

bool transferEdited(const ViewerState& state) {
  if (state.transferPoints.empty()) return false;  // nothing loaded yet
  const std::vector<render::ControlPoint> preset = presetPoints(render::TransferPreset(state.transferPreset));
  return !std::equal(state.transferPoints.begin(), state.transferPoints.end(), preset.begin(), preset.end(),
                     [](const render::ControlPoint& a, const render::ControlPoint& b) {
                       return a.s == b.s && a.rgba == b.rgba;
                     });
}

void chooseScalar(ViewerState& state, ScalarChoice scalar) {
  state.scalar = scalar;
  if (transferEdited(state)) return;  // the user's own colours stay
  state.transferPreset = int(presetFor(scalar));
  state.transferPoints = presetPoints(presetFor(scalar));
}

sim::ViewDefaults viewDefaults(const ViewerState& state) {
  sim::ViewDefaults v;
  v.mode = "volume";  // also for FillOnly, a benchmark mode with no --render name
  for (RenderMode m : {RenderMode::Volume, RenderMode::Surface, RenderMode::Wireframe, RenderMode::Points,
                       RenderMode::VolumeSurface})
    if (toRenderMode(m) == state.render.mode) v.mode = toString(m);
  v.scalar = scalarName(state.scalar);
  v.transfer = render::presetName(render::TransferPreset(state.transferPreset));
  v.opticalDepth = state.opticalDepth;
  if (transferEdited(state))  // the user's own points: saved so nothing they made is lost
    for (const render::ControlPoint& p : state.transferPoints)
      v.transferPoints.push_back({p.s, p.rgba.r, p.rgba.g, p.rgba.b, p.rgba.a});
  v.background = glm::dvec3(state.render.background);
  v.lighting = state.render.lighting.enabled;
  const render::Lighting& l = state.render.lighting;
  v.shading = {l.ambient, l.diffuse, l.specular, l.shininess};
  v.autoRange = state.render.autoRange;
  v.scalarMax = state.render.simulationRange.y;
  v.overlayColour = glm::dvec4(state.render.overlayColour);
  return v;
}

void applyRenderChoices(ViewerState& state) {
  state.render.opacityScale = float(state.opticalDepth / std::max(state.meanChord, 1e-9));
  if (!state.transferPoints.empty())
    state.render.transfer = render::TransferFunction::fromControlPoints(state.transferPoints);
  switch (state.scalar) {
    case ScalarChoice::Dataset: state.render.scalar = render::ScalarSource::Dataset; break;
    case ScalarChoice::StrainEnergy:
    case ScalarChoice::VonMises:
      state.render.scalar = render::ScalarSource::Simulation;  // both backends have the buffer
      break;
    case ScalarChoice::Distance: state.render.scalar = render::ScalarSource::Distance; break;
  }
}

}  // namespace mfem::app
