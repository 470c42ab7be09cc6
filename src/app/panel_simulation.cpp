#include "app/panels.h"
#include "app/paths.h"
#include "app/resolution_table.h"

#include <imgui.h>

#include <algorithm>
#include <cmath>

namespace mfem::app {
namespace {

constexpr double kMinE = 1e2, kMaxE = 1e10;  // Pa: from jelly to steel-like stiffness

bool sliderDouble(const char* label, double& v, double lo, double hi, const char* fmt, bool logarithmic = false) {
  return ImGui::SliderScalar(label, ImGuiDataType_Double, &v, &lo, &hi, fmt,
                             logarithmic ? ImGuiSliderFlags_Logarithmic : ImGuiSliderFlags_None);
}

// Kernel, support and integration change the neighbour sets or the MLS vectors: the solver redoes its
// precompute when they differ, so the support slider only applies on release.
void precomputeControls(sim::Settings& s) {
  int kernel = int(s.kernel);
  if (ImGui::Combo("kernel", &kernel, "normal (poly6)\0spiky\0blobby\0")) s.kernel = sim::Kernel(kernel);
  static double support = 0.0;
  if (!ImGui::IsAnyItemActive() || support == 0.0) support = s.support;
  sliderDouble("support x edge", support, 1.2, 4.0, "%.2f");
  if (ImGui::IsItemDeactivatedAfterEdit()) s.support = support;
  int integration = int(s.integration);
  if (ImGui::Combo("integration", &integration, "nodal (the paper)\0consistent\0")) s.integration = sim::Integration(integration);
  if (ImGui::IsItemHovered())
    ImGui::SetTooltip("consistent: the MLS vectors corrected so that the nodal sums integrate\n"
                      "constant gradients exactly (docs/DESIGN.md section 2)");
  ImGui::TextDisabled("kernel, support and integration re-run the\nprecompute and restart the body from rest");
}

// A slider whose value reaches the settings on release: nu and kv change the shape of the stiffness,
// so the spectral substep rule re-estimates omega_max (~120 force evaluations) for each new value.
void sliderOnRelease(const char* label, double& target, double lo, double hi, const char* fmt, double& held) {
  if (!ImGui::IsAnyItemActive() || std::isnan(held)) held = target;
  sliderDouble(label, held, lo, hi, fmt);
  if (ImGui::IsItemDeactivatedAfterEdit()) target = held;
}

void substepControls(ViewerState& state, const ViewerStats& stats) {
  sim::Settings& s = state.settings;
  int rule = int(s.substepRule);
  if (ImGui::Combo("substep rule", &rule, "spectral (omega_max)\0geometric (0.3 a / c_p)\0"))
    s.substepRule = sim::SubstepRule(rule);
  if (s.substepRule == sim::SubstepRule::Spectral) sliderDouble("safety x limit", s.spectralSafety, 0.1, 1.0, "%.2f");
  bool automatic = s.substeps == 0;
  if (ImGui::Checkbox("auto substeps", &automatic)) s.substeps = automatic ? 0 : std::max(stats.requiredSubsteps, 1);
  ImGui::SameLine();
  if (automatic) {
    ImGui::Text("= %d per frame", stats.requiredSubsteps);
  } else {
    ImGui::SetNextItemWidth(120);
    ImGui::SliderInt("##substeps", &s.substeps, 1, 400, "%d", ImGuiSliderFlags_Logarithmic);
  }
  ImGui::SetNextItemWidth(120);
  if (ImGui::InputInt("max substeps per frame", &state.maxSubstepsPerFrame, 100, 1000))
    state.maxSubstepsPerFrame = std::max(state.maxSubstepsPerFrame, 1);
  slowMotionNote(stats);
}

}  // namespace

void slowMotionNote(const ViewerStats& stats) {
  if (stats.simulatedFraction >= 1.0) return;
  ImGui::TextColored(ImVec4(1.0f, 0.75f, 0.3f, 1.0f), "slow motion: simulated %.*f%% of real time (%d of %d substeps)",
                     stats.simulatedFraction < 0.01 ? 2 : 0, 100.0 * stats.simulatedFraction, stats.substeps,
                     stats.requiredSubsteps);
}

// The measured trade at about this many points (data/resolution_sweep.csv), for the bodies it has.
static void resolutionNote(std::size_t points) {
  static const std::vector<ResolutionRow> table = [] {
    try {
      return loadResolutionTable(dataDir() / "resolution_sweep.csv");
    } catch (const std::exception&) {
      return std::vector<ResolutionRow>{};  // a damaged table only loses the note
    }
  }();
  for (const char* body : {"liver", "raptor"})
    if (const std::optional<ResolutionRow> r = nearestRow(table, body, points))
      ImGui::TextDisabled("measured, %s at %zu points: %s %+.1f %%%s, %.0f ms/frame CPU", body, r->points,
                          r->againstCalculix ? "max|u|" : "head", r->errorPct,
                          r->againstCalculix ? " vs CalculiX C3D10" : " vs all its vertices", r->cpuMs);
}

void simulationPanel(ViewerState& state, const ViewerStats& stats) {
  if (!ImGui::CollapsingHeader("Simulation", ImGuiTreeNodeFlags_DefaultOpen)) return;
  sim::Settings& s = state.settings;
  sim::Material& m = s.material;
  if (ImGui::Button(state.paused ? "Run (space)" : "Pause (space)")) state.paused = !state.paused;
  ImGui::SameLine();
  if (ImGui::Button("Step (S)")) state.singleStep = true;
  ImGui::SameLine();
  if (ImGui::Button("Reset (R)")) state.reset = true;
  ImGui::SetNextItemWidth(120);
  ImGui::InputInt("simulation points", &state.simulationPoints, 100, 1000);
  state.simulationPoints = std::max(state.simulationPoints, 0);
  ImGui::SameLine();
  if (ImGui::Button("Apply##points")) state.resample = sim::SimulationPoints{std::size_t(state.simulationPoints), {}};
  ImGui::TextDisabled("%zu simulation points for %zu rendered vertices\n(0: the mesh's own vertices; Apply restarts from rest)",
                      stats.points, stats.renderVertices);
  resolutionNote(stats.points);
  precomputeControls(s);
  int model = int(m.model);  // keeps the state: same points and neighbourhoods (sim::needsRestart)
  const auto label = [](void*, int i, const char** text) {
    *text = sim::materialModels()[std::size_t(i)].label;
    return true;
  };
  if (ImGui::Combo("material model", &model, label, nullptr, int(sim::materialModels().size())))
    m.model = sim::materialModels()[std::size_t(model)].model;
  sliderDouble("E [Pa]", m.E, kMinE, kMaxE, "%.3g", true);
  static double nu = NAN, kv = NAN, stabilization = NAN;
  sliderOnRelease("nu", m.nu, 0.0, 0.49, "%.3f", nu);
  sliderDouble("density [kg/m3]", m.density, 10.0, 2e4, "%.0f", true);
  sliderDouble("frame dt [s]", s.dt, 1e-4, 0.05, "%.5f", true);
  substepControls(state, stats);
  sliderDouble("damping [1/s]", m.damping, 0.0, 50.0, "%.2f");
  sliderOnRelease("kv [Pa]", m.kv, 0.0, 1e7, "%.3g", kv);
  sliderOnRelease("tet stabilisation c", m.stabilization, 0.0, 2.0, "%.3g", stabilization);
  ImGui::TextDisabled("nu, kv and c apply on release (they re-estimate\nthe stable step); c restarts the body from rest");
  if (stats.stabilizationScale < 1.0)
    ImGui::TextDisabled("points coarser than the mesh: tet term\nat c x %.2f (the mesh's k x spacing kept)", stats.stabilizationScale);
  if (stats.shellPoints > 0 && m.stabilization > 0.0)
    ImGui::TextDisabled("one tet thick at %zu of %zu points: the shell\npenalty there in place of the tet term", stats.shellPoints,
                        stats.points);
  ImGui::InputScalarN("gravity [m/s2]", ImGuiDataType_Double, &s.gravity.x, 3, nullptr, nullptr, "%.2f");
  ImGui::Checkbox("mouse drag (Ctrl + left drag, or drag mode)", &s.drag);
  sliderDouble("drag stiffness [1/s2]", s.dragStiffness, 10.0, 1e6, "%.3g", true);
  ImGui::Checkbox("drag mode: plain left drag grabs (D)", &state.dragMode);
}

}  // namespace mfem::app
