#include "app/panels.h"

#include "app/paths.h"

#include <imgui.h>
#include <imgui_stdlib.h>

namespace mfem::app {
namespace {

void saveControls(ViewerState& state) {
  ImGui::InputText("scene name", &state.saveName);
  const std::filesystem::path target = dataDir() / "scenes" / (state.saveName + ".json");
  if (ImGui::Button("Save settings as new scene")) {
    state.overwriteConfirmed = false;
    if (std::filesystem::exists(target))
      ImGui::OpenPopup("overwrite?");
    else
      state.saveScene = target;
  }
  if (ImGui::BeginPopupModal("overwrite?", nullptr, ImGuiWindowFlags_AlwaysAutoResize)) {
    ImGui::Text("%s exists. Replace it?", target.filename().string().c_str());
    if (ImGui::Button("Replace")) {
      state.saveScene = target;
      state.overwriteConfirmed = true;
      ImGui::CloseCurrentPopup();
    }
    ImGui::SameLine();
    if (ImGui::Button("Cancel")) ImGui::CloseCurrentPopup();
    ImGui::EndPopup();
  }
}

}  // namespace

void scenePanel(ViewerState& state, const ViewerStats& stats) {
  if (!ImGui::CollapsingHeader("Scene", ImGuiTreeNodeFlags_DefaultOpen)) return;
  ImGui::TextWrapped("file: %s", stats.file.string().c_str());
  if (ImGui::BeginListBox("##scenes", ImVec2(-1, 5 * ImGui::GetTextLineHeightWithSpacing()))) {
    for (const auto& scene : listScenes())
      if (ImGui::Selectable(scene.filename().string().c_str(), scene == stats.file)) state.open = scene;
    ImGui::EndListBox();
  }
  if (ImGui::Button("Reload")) state.reload = true;
  saveControls(state);
  ImGui::InputText("export name", &state.exportName);
  if (ImGui::Button("Export .tet")) state.exportFile = state.exportName + ".tet";
  ImGui::SameLine();
  if (ImGui::Button("Export .vtu")) state.exportFile = state.exportName + ".vtu";
  ImGui::SameLine();
  if (ImGui::Button("Screenshot (P)")) state.screenshot = true;
  if (!state.message.empty()) ImGui::TextWrapped("%s", state.message.c_str());
}

void statsPanel(const ViewerStats& stats) {
  if (!ImGui::CollapsingHeader("Stats", ImGuiTreeNodeFlags_DefaultOpen)) return;
  if (stats.renderVertices != stats.points)  // simulated on points of its own (scene key simulation)
    ImGui::Text("%zu simulation points, %zu rendered vertices, %zu tets, backend %s", stats.points, stats.renderVertices,
                stats.tets, stats.backend.c_str());
  else
    ImGui::Text("%zu points, %zu tets, backend %s", stats.points, stats.tets, stats.backend.c_str());
  ImGui::Text("substeps per frame: %d (real time needs %d)", stats.substeps, stats.requiredSubsteps);
  slowMotionNote(stats);
  const auto ms = [](const std::optional<double>& v) { return v ? *v : -1.0; };
  ImGui::Text("GPU ms: simulation %.2f, rendering %.2f", ms(stats.simulationMs), ms(stats.renderMs));
  if (!stats.simulationMs || !stats.renderMs) ImGui::TextDisabled("(-1: timer queries not available yet)");
  std::vector<float> history(stats.frameMs.begin(), stats.frameMs.end());
  ImGui::PlotLines("##ms", history.data(), int(history.size()), 0, "sim + render ms, last 5 s", 0.0f,
                   FLT_MAX, ImVec2(-1, 60));
  if (stats.invertedTets)
    ImGui::Text("folded (inverted) tets: %zu of %zu", *stats.invertedTets, stats.tets);
  else
    ImGui::TextDisabled("folded (inverted) tets: not measured yet");
  ImGui::Text("watchdog events: %zu", stats.watchdogEvents);
  if (!stats.watchdogCause.empty()) ImGui::TextWrapped("last cause: %s", stats.watchdogCause.c_str());
}

void helpPanel() {
  if (!ImGui::CollapsingHeader("Help")) return;
  ImGui::TextUnformatted(
      "left drag        orbit\n"
      "middle / shift   pan\n"
      "wheel            zoom\n"
      "ctrl + left drag drag the body (or D: drag mode)\n"
      "F fit  O ortho/perspective\n"
      "space pause/run  S single step  R reset\n"
      "P or F12 screenshot  Esc quit\n"
      "drop a mesh or scene file to open it");
}

void drawPanels(ViewerState& state, const ViewerStats& stats) {
  const ImVec2 display = ImGui::GetIO().DisplaySize;
  ImGui::SetNextWindowPos(ImVec2(8, 8), ImGuiCond_Once);
  ImGui::SetNextWindowSize(ImVec2(360, display.y - 16), ImGuiCond_Once);
  ImGui::Begin("meshless-fem");
  ImGui::PushItemWidth(-150);  // room for the labels
  simulationPanel(state, stats);
  renderingPanel(state, stats);
  ImGui::PopItemWidth();
  ImGui::End();
  ImGui::SetNextWindowPos(ImVec2(display.x - 328, 8), ImGuiCond_Once);
  ImGui::SetNextWindowSize(ImVec2(320, display.y * 0.75f), ImGuiCond_Once);
  ImGui::Begin("Scene and stats");
  ImGui::PushItemWidth(-110);
  scenePanel(state, stats);
  statsPanel(stats);
  helpPanel();
  ImGui::PopItemWidth();
  ImGui::End();
}

}  // namespace mfem::app
