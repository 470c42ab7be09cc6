#pragma once
// InputController: the one place mouse and keyboard events become camera moves, body dragging and
// commands. The GLFW window feeds it from its callbacks, and tests feed it the same calls (the
// scripted-drag hook), so a test exercises exactly the code a user's mouse does.
//
// Mouse: left drag orbits; middle drag or shift + left drag pans; wheel zooms. Dragging the body
// is Ctrl + left drag, or plain left drag while drag mode is on (key D or the UI checkbox). We
// chose an explicit modifier over "did the press hit the body?" because that question is answered
// on the GPU (GpuSolver's pick pass) and knowing it on the CPU would need a readback; the solver
// still decides which point is grabbed, and a press that misses the body simply grabs nothing.
// Keys: space pause/run, S single step, R reset, F fit, O perspective/orthographic, D drag mode,
// F12 or P screenshot, Esc quit.
#include "app/orbit_camera.h"

#include <glm/glm.hpp>

namespace mfem::app {

enum class MouseButton { Left, Middle, Right };
enum class Key { Space, S, R, F, O, D, P, F12, Escape, Other };

struct Modifiers {
  bool shift = false;
  bool ctrl = false;
};

// One-shot requests collected since the last takeCommands().
struct Commands {
  bool togglePause = false, singleStep = false, reset = false, fit = false;
  bool screenshot = false, quit = false;
};

class InputController {
 public:
  explicit InputController(OrbitCamera& camera) : camera_(camera) {}

  void setViewport(glm::ivec2 viewport) { viewport_ = viewport; }
  // uiCaptured: ImGui wants this event (the cursor is over a panel); presses are then ignored,
  // releases and moves are always processed so no drag gets stuck.
  void mouseButton(MouseButton button, bool pressed, Modifiers mods, bool uiCaptured = false);
  void cursor(glm::vec2 pixel);  // top-left origin, y down
  void scroll(float steps, bool uiCaptured = false);
  void key(Key key, bool uiCaptured = false);

  bool dragging() const { return mode_ == Mode::DragBody; }
  glm::vec2 cursorPixel() const { return cursor_; }
  // World ray under the cursor (for the solver's pick).
  Ray cursorRay() const { return camera_.ray(cursor_, viewport_); }
  bool dragMode = false;  // plain left drag drags the body

  Commands takeCommands();

 private:
  enum class Mode { None, Orbit, Pan, DragBody };
  OrbitCamera& camera_;
  glm::ivec2 viewport_{1, 1};
  glm::vec2 cursor_{0.0f};
  Mode mode_ = Mode::None;
  Commands commands_;
};

}  // namespace mfem::app
