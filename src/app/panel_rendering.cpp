#include "app/panels.h"

#include <imgui.h>

#include <algorithm>
#include <optional>

namespace mfem::app {
namespace {

void transferEditor(ViewerState& state) {
  int preset = state.transferPreset;
  if (ImGui::Combo("transfer preset", &preset, "tissue\0rainbow\0grayscale\0stress\0")) {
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

// What the colours mean: the transfer function as a colour bar (alpha shown as a floor of 0.35 so
// low-opacity colours stay visible), the scalar's name, units and the range it spans.
void legend(const ViewerState& state, const ViewerStats& stats) {
  const bool dataset = state.scalar == ScalarChoice::Dataset && stats.hasDatasetScalar;
  const bool simulation = state.scalar == ScalarChoice::StrainEnergy || state.scalar == ScalarChoice::VonMises;
  std::optional<glm::vec2> range;
  const char* name = "distance to surface";
  const char* units = "(normalised: 0 on the surface, 1 deepest)";
  if (dataset) range = stats.datasetRange, name = "dataset scalar", units = "";
  if (!dataset && !simulation) range = glm::vec2(0, 1);
  if (simulation) {
    name = state.scalar == ScalarChoice::VonMises ? "von Mises stress" : "strain energy density";
    units = state.scalar == ScalarChoice::VonMises ? "Pa" : "J/m^3";
    range = state.render.autoRange ? stats.shownRange : std::optional<glm::vec2>(state.render.simulationRange);
  }
  ImGui::Text("%s %s", name, units);
  const ImVec2 origin = ImGui::GetCursorScreenPos();
  const float width = std::max(ImGui::GetContentRegionAvail().x, 64.0f), height = 14.0f;
  ImDrawList* draw = ImGui::GetWindowDrawList();
  constexpr int kBands = 64;
  for (int i = 0; i < kBands; ++i) {
    const glm::vec4 c = state.render.transfer.sample((float(i) + 0.5f) / kBands);
    const float x0 = origin.x + width * float(i) / kBands, x1 = origin.x + width * float(i + 1) / kBands;
    draw->AddRectFilled({x0, origin.y}, {x1, origin.y + height},
                        ImGui::ColorConvertFloat4ToU32({c.r, c.g, c.b, 0.35f + 0.65f * c.a}));
  }
  ImGui::Dummy({width, height});
  if (!range) {
    ImGui::TextDisabled("range: waiting for the GPU");
    return;
  }
  ImGui::Text("%.3g", range->x);
  ImGui::SameLine(std::max(0.0f, width - ImGui::CalcTextSize("0000000000").x));
  ImGui::Text("%10.3g", range->y);
}

}  // namespace

void renderingPanel(ViewerState& state, const ViewerStats& stats) {
  if (!ImGui::CollapsingHeader("Rendering", ImGuiTreeNodeFlags_DefaultOpen)) return;
  render::RenderSettings& r = state.render;
  int mode = r.mode == render::Mode::VolumeSurface ? 4 : std::min(int(r.mode), 3);
  if (ImGui::Combo("mode", &mode, "volume (HAPT)\0surface\0wireframe\0points\0volume + surface\0"))
    r.mode = mode == 4 ? render::Mode::VolumeSurface : render::Mode(mode);
  int scalar = int(state.scalar);
  if (ImGui::Combo("scalar", &scalar, "dataset\0strain energy\0von Mises\0distance to surface\0"))
    chooseScalar(state, ScalarChoice(scalar));  // with the preset designed for it
  if (state.scalar == ScalarChoice::Dataset && !stats.hasDatasetScalar)
    ImGui::TextDisabled("the mesh has no scalar: showing the fallback");
  if (state.scalar == ScalarChoice::StrainEnergy || state.scalar == ScalarChoice::VonMises) {
    ImGui::Checkbox("auto range (GPU min/max)", &r.autoRange);
    if (!r.autoRange)
      ImGui::SliderFloat("scalar max", &r.simulationRange.y, 1e-3f, 1e7f, "%.3g", ImGuiSliderFlags_Logarithmic);
  }
  transferEditor(state);
  legend(state, stats);
  ImGui::SliderFloat("optical depth", &state.opticalDepth, 0.05f, 100.0f, "%.3g", ImGuiSliderFlags_Logarithmic);
  if (ImGui::IsItemHovered())
    ImGui::SetTooltip("extinction across the body's mean chord (%.3g m) at transfer alpha 1", state.meanChord);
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
