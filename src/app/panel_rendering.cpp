#include "app/panels.h"

#include <imgui.h>

#include <algorithm>

namespace mfem::app {
namespace {

void transferEditor(ViewerState& state) {
  int preset = state.transferPreset;
  if (ImGui::Combo("transfer preset", &preset, "tissue\0rainbow\0grayscale\0")) {
    state.transferPreset = preset;
    state.transferPoints = presetPoints(render::TransferPreset(preset));
  }
  if (!ImGui::TreeNode("transfer function points")) return;
  auto& points = state.transferPoints;
  for (std::size_t i = 0; i < points.size(); ++i) {
    ImGui::PushID(int(i));
    ImGui::SetNextItemWidth(80);
    ImGui::SliderFloat("##s", &points[i].s, 0.0f, 1.0f, "s %.2f");
    ImGui::SameLine();
    ImGui::ColorEdit4("##rgba", &points[i].rgba.x, ImGuiColorEditFlags_NoInputs | ImGuiColorEditFlags_AlphaBar);
    ImGui::SameLine();
    ImGui::SetNextItemWidth(80);
    ImGui::SliderFloat("##a", &points[i].rgba.w, 0.0f, 1.0f, "a %.2f");
    ImGui::SameLine();
    const bool remove = points.size() > 1 && ImGui::SmallButton("x");
    ImGui::PopID();
    if (remove) {
      points.erase(points.begin() + std::ptrdiff_t(i));
      break;
    }
  }
  if (ImGui::SmallButton("add point")) points.push_back({0.5f, {1.0f, 1.0f, 1.0f, 0.5f}});
  ImGui::TreePop();
}

}  // namespace

void renderingPanel(ViewerState& state, const ViewerStats& stats) {
  if (!ImGui::CollapsingHeader("Rendering", ImGuiTreeNodeFlags_DefaultOpen)) return;
  render::RenderSettings& r = state.render;
  int mode = r.mode == render::Mode::VolumeSurface ? 4 : std::min(int(r.mode), 3);
  if (ImGui::Combo("mode", &mode, "volume (HAPT)\0surface\0wireframe\0points\0volume + surface\0"))
    r.mode = mode == 4 ? render::Mode::VolumeSurface : render::Mode(mode);
  int scalar = int(state.scalar);
  ImGui::Combo("scalar", &scalar, "dataset\0strain energy\0von Mises\0distance to surface\0");
  state.scalar = ScalarChoice(scalar);
  if (state.scalar == ScalarChoice::Dataset && !stats.hasDatasetScalar)
    ImGui::TextDisabled("the mesh has no scalar: showing the fallback");
  if (state.scalar == ScalarChoice::StrainEnergy || state.scalar == ScalarChoice::VonMises)
    ImGui::SliderFloat("scalar max", &r.simulationRange.y, 1e-3f, 1e7f, "%.3g", ImGuiSliderFlags_Logarithmic);
  transferEditor(state);
  ImGui::SliderFloat("opacity / unit length", &r.opacityScale, 1e-2f, 1e4f, "%.3g", ImGuiSliderFlags_Logarithmic);
  ImGui::ColorEdit3("background", &r.background.x);
  if (r.mode == render::Mode::Volume || r.mode == render::Mode::VolumeSurface) {  // shading of the volume modes
    render::Lighting& l = r.lighting;
    ImGui::Checkbox("gradient shading", &l.enabled);
    if (l.enabled) {
      ImGui::SliderFloat("ambient", &l.ambient, 0.0f, 1.0f);
      ImGui::SliderFloat("diffuse", &l.diffuse, 0.0f, 1.0f);
      ImGui::SliderFloat("specular", &l.specular, 0.0f, 1.0f);
      ImGui::SliderFloat("shininess", &l.shininess, 1.0f, 128.0f, "%.0f", ImGuiSliderFlags_Logarithmic);
    }
    if (r.mode == render::Mode::VolumeSurface) ImGui::ColorEdit4("surface colour, opacity", &r.overlayColour.x);
  }
}

}  // namespace mfem::app
