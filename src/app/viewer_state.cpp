#include "app/viewer_state.h"

#include <algorithm>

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
  switch (state.render.mode) {
    case render::Mode::Surface: v.mode = "surface"; break;
    case render::Mode::Wireframe: v.mode = "wireframe"; break;
    case render::Mode::Points: v.mode = "points"; break;
    case render::Mode::VolumeSurface: v.mode = "volume+surface"; break;
    case render::Mode::Volume:
    case render::Mode::FillOnly: v.mode = "volume"; break;  // FillOnly is a benchmark mode
  }
  switch (state.scalar) {
    case ScalarChoice::Dataset: v.scalar = "dataset"; break;
    case ScalarChoice::StrainEnergy: v.scalar = "strainEnergy"; break;
    case ScalarChoice::VonMises: v.scalar = "vonMises"; break;
    case ScalarChoice::Distance: v.scalar = "distance"; break;
  }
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
