#pragma once
// The windowed viewer's steps between the lines of main()'s loop: set-up of the panel state from a
// session, key commands, the panels' one-shot requests (open, reload, reset, save, export,
// screenshot) and the stats. Each runs on the CPU side of the loop; only the export and screenshot
// requests read GPU memory back, because the user asked for exactly that.
#include "app/frame_timer.h"
#include "app/input.h"
#include "app/options.h"
#include "app/orbit_camera.h"
#include "app/session.h"
#include "app/viewer_state.h"

#include <ostream>

namespace mfem::app {

ViewerState initialState(const Session& session, const Options& options);
// Key commands into the state (pause, step, reset, fit, screenshot); returns false on quit.
bool applyCommands(const Commands& commands, ViewerState& state, OrbitCamera& camera, const Session& session);
// Acts on state.open / reload / reset / saveScene / exportFile; errors land in state.message.
// Opening or reloading replaces the session (and refits the camera).
void handleRequests(ViewerState& state, Session& session, OrbitCamera& camera, const Options& options);
// Timer queries that have arrived, sizes, substeps, watchdog (no readback).
void updateStats(ViewerStats& stats, Session& session, FrameTimer& simulationTimer, const ViewerState& state);
// Writes the window's last frame to the requested or a numbered file; message in the state.
void takeScreenshot(ViewerState& state, glm::ivec2 size, const std::filesystem::path& file);

render::Mode toRenderMode(RenderMode mode);

}  // namespace mfem::app
