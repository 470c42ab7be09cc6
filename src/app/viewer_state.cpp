#include "app/viewer_state.h"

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

void applyRenderChoices(ViewerState& state) {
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
