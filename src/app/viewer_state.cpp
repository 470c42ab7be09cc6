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

void chooseScalar(ViewerState& state, ScalarChoice scalar) {
  state.scalar = scalar;
  state.transferPreset = int(presetFor(scalar));
  state.transferPoints = presetPoints(presetFor(scalar));
}

sim::ViewDefaults viewDefaults(const ViewerState& state) {
  static const char* modes[] = {"volume", "surface", "wireframe", "points", "volume", "volume+surface"};
  static const char* scalars[] = {"dataset", "strainEnergy", "vonMises", "distance"};
  sim::ViewDefaults v;
  v.mode = modes[int(state.render.mode)];  // FillOnly (a benchmark mode) saves as volume
  v.scalar = scalars[int(state.scalar)];
  v.transfer = render::presetName(render::TransferPreset(state.transferPreset));
  v.opticalDepth = state.opticalDepth;
  const std::vector<render::ControlPoint> preset = presetPoints(render::TransferPreset(state.transferPreset));
  const bool edited = !std::equal(state.transferPoints.begin(), state.transferPoints.end(), preset.begin(), preset.end(),
                                  [](const render::ControlPoint& a, const render::ControlPoint& b) {
                                    return a.s == b.s && a.rgba == b.rgba;
                                  });
  if (edited)  // the user's own points: saved so nothing they made is lost
    for (const render::ControlPoint& p : state.transferPoints)
      v.transferPoints.push_back({p.s, p.rgba.r, p.rgba.g, p.rgba.b, p.rgba.a});
  v.background = glm::dvec3(state.render.background);
  v.lighting = state.render.lighting.enabled;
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
