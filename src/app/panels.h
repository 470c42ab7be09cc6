#pragma once
// The viewer's Dear ImGui panels. Each reads and writes only ViewerState (plain data) and reads
// ViewerStats; none touches the solver's or the renderer's GL objects.
#include "app/viewer_state.h"

namespace mfem::app {

void simulationPanel(ViewerState& state, const ViewerStats& stats);  // material, kernel, dt, substeps...
void renderingPanel(ViewerState& state, const ViewerStats& stats);   // mode, scalar, transfer function
void scenePanel(ViewerState& state, const ViewerStats& stats);       // scenes, reload, save, export
void statsPanel(const ViewerStats& stats);                           // sizes, timings, plot, watchdog
void helpPanel();                                                    // mouse and keys
// "slow motion: simulated x% of real time" when the viewer's substep cap is below what the CFL
// rule needs (ViewerState::maxSubstepsPerFrame); nothing otherwise.
void slowMotionNote(const ViewerStats& stats);

// All of the above, laid out down the window's left and right edges.
void drawPanels(ViewerState& state, const ViewerStats& stats);

}  // namespace mfem::app
