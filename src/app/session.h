#pragma once
// Session: one opened scene or mesh with its solver and renderer, what the viewer replaces when a
// file is dropped, chosen or reloaded. Needs a current GL 4.5 context (renderer, GPU solver).
#include "app/input.h"
#include "app/open_input.h"
#include "app/simulation.h"
#include "app/viewer_state.h"
#include "render/grab_marker.h"
#include "render/renderer.h"

#include <memory>

namespace mfem::app {

struct Session {
  Input input;
  std::unique_ptr<Simulation> simulation;
  std::unique_ptr<render::Renderer> renderer;
  std::unique_ptr<render::GrabMarker> marker;  // drawn while the user drags
};

// openInput + makeSimulation + Renderer; throws what they throw (messages ready to print).
Session openSession(const std::filesystem::path& file, Backend backend, const std::vector<std::string>& overrides);

// The frame's simulation half, shared by the window loop and the tests: the mouse ray and button
// state go to the solver (no readback), then one frame of `settings` (at most maxSubsteps
// substeps, <= 0: no cap; see Simulation::step) unless `advance` is false.
void simulateFrame(Simulation& simulation, const sim::Settings& settings, int maxSubsteps, const InputController& input,
                   bool advance);

// The frame's rendering half: draws the current state with the state's render settings into the
// bound framebuffer (simulation scalars when the choice and the backend have them); while `input`
// drags, the grabbed point and the drag target on top (session.marker).
void drawFrame(Session& session, const render::Camera& camera, const ViewerState& state,
               const InputController* input = nullptr);

// Bounds to fit the camera to: the rest bounds, extended down to the floor when there is one.
std::pair<glm::vec3, glm::vec3> sceneBounds(const Session& session);

}  // namespace mfem::app
