#include "app/input.h"

namespace mfem::app {

void InputController::mouseButton(MouseButton button, bool pressed, Modifiers mods, bool uiCaptured) {
  if (!pressed) {
    mode_ = Mode::None;
    return;
  }
  if (uiCaptured || mode_ != Mode::None) return;
  if (button == MouseButton::Middle || (button == MouseButton::Left && mods.shift))
    mode_ = Mode::Pan;
  else if (button == MouseButton::Left && (mods.ctrl || dragMode))
    mode_ = Mode::DragBody;
  else if (button == MouseButton::Left)
    mode_ = Mode::Orbit;
}

void InputController::cursor(glm::vec2 pixel) {
  const glm::vec2 delta = pixel - cursor_;
  cursor_ = pixel;
  if (mode_ == Mode::Orbit) camera_.orbit(delta);
  if (mode_ == Mode::Pan) camera_.pan(delta, viewport_);
}

void InputController::scroll(float steps, bool uiCaptured) {
  if (!uiCaptured) camera_.zoom(steps);
}

void InputController::key(Key key, bool uiCaptured) {
  if (uiCaptured) return;
  switch (key) {
    case Key::Space: commands_.togglePause = true; break;
    case Key::S: commands_.singleStep = true; break;
    case Key::R: commands_.reset = true; break;
    case Key::F: commands_.fit = true; break;
    case Key::O: camera_.setPerspective(!camera_.perspective()); break;
    case Key::D: dragMode = !dragMode; break;
    case Key::P:
    case Key::F12: commands_.screenshot = true; break;
    case Key::Escape: commands_.quit = true; break;
    case Key::Other: break;
  }
}

Commands InputController::takeCommands() {
  Commands c = commands_;
  commands_ = {};
  return c;
}

}  // namespace mfem::app
