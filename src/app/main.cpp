// meshless-fem: parse args -> window/context -> load scene -> frame loop -> RAII teardown.
// The loop: poll; ui(settings); solver.step(settings); renderer.draw(); ImGui; swap. Nothing in
// it reads GPU memory back except what the user asks for (export, screenshot).
#include "app/frame_timer.h"
#include "app/headless.h"
#include "app/imgui_layer.h"
#include "app/input.h"
#include "app/options.h"
#include "app/orbit_camera.h"
#include "app/panels.h"
#include "app/paths.h"
#include "app/session.h"
#include "app/viewer.h"
#include "app/window.h"
#include "gl/shader.h"

#include <iostream>

using namespace mfem;

namespace {

int runWindowed(const app::Options& options, const std::filesystem::path& file) {
  app::OrbitCamera camera;
  app::InputController input(camera);
  app::Window window({options.width, options.height}, "meshless-fem", options.vsync, input);
  app::ImGuiLayer imgui(window.handle());
  app::Session session = app::openSession(file, options.backend, options.overrides);
  app::ViewerState state = app::initialState(session, options);
  app::ViewerStats stats;
  app::FrameTimer simulationTimer;
  app::applyCommands({.fit = true}, state, camera, session);

  const int frames = options.frames.value_or(-1);  // -1: until the window closes
  for (int frame = 1; !window.shouldClose(); ++frame) {
    window.poll();
    if (window.iconified()) {  // skip all work while minimised
      window.waitEvents();
      continue;
    }
    if (auto dropped = window.takeDroppedFile()) state.open = dropped;
    if (!app::applyCommands(input.takeCommands(), state, camera, session)) window.requestClose();
    state.dragMode = input.dragMode;  // the D key toggles it, so does the panel checkbox

    imgui.newFrame();
    app::drawPanels(state, stats);  // ui(settings): writes only the plain ViewerState
    input.dragMode = state.dragMode;
    app::handleRequests(state, session, camera, options);
    app::applyRenderChoices(state);

    const glm::ivec2 size = window.framebufferSize();
    input.setViewport(size);
    simulationTimer.begin();
    app::simulateFrame(*session.simulation, state.settings, state.maxSubstepsPerFrame, input,
                       !state.paused || state.singleStep);
    simulationTimer.end();
    state.singleStep = false;
    glBindFramebuffer(GL_FRAMEBUFFER, 0);
    app::drawFrame(session, camera.camera(size), state, &input);  // renderer.draw(), grab marker
    imgui.render();

    const bool last = frame == frames;
    if (state.screenshot || (last && options.screenshot))
      app::takeScreenshot(state, size, last && options.screenshot
                                           ? *options.screenshot
                                           : std::filesystem::path("meshless-fem-" + std::to_string(frame) + ".png"));
    window.swap();
    app::updateStats(stats, session, simulationTimer, state);
    if (last) window.requestClose();
    if (!state.message.empty() && last) std::cout << state.message << '\n';
  }
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  app::Options options;
  try {
    options = app::parseOptions(argc, argv);
  } catch (const app::UsageError& e) {
    std::cerr << e.what() << '\n';
    return 2;
  }
  if (options.help) {
    std::cout << app::usageText();
    return 0;
  }
  try {
    if (options.dataDir) app::setDataDir(*options.dataDir);
    if (options.shaderDir) gl::setShaderDir(*options.shaderDir);
    const std::filesystem::path file = options.file.value_or(app::defaultScene());
    if (options.headless)
      app::runHeadless(options, app::openInput(file, options.overrides), std::cout);
    else
      return runWindowed(options, file);
  } catch (const std::exception& e) {
    std::cerr << "meshless-fem: " << e.what() << '\n';
    return 1;
  }
  return 0;
}
