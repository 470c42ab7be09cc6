#include "app/input.h"

#include <gtest/gtest.h>

using namespace mfem::app;

namespace {
struct Rig {
  OrbitCamera camera;
  InputController input{camera};
  Rig() {
    camera.fit({-1, -1, -1}, {1, 1, 1});
    input.setViewport({800, 600});
    input.cursor({400, 300});
  }
  glm::vec3 eyeDirection() { return camera.ray({400, 300}, {800, 600}).dir; }
};
}  // namespace

TEST(Input, LeftDragOnEmptySpaceOrbitsAndDoesNotGrab) {
  Rig r;
  const glm::vec3 before = r.eyeDirection();
  r.input.mouseButton(MouseButton::Left, true, {});
  r.input.cursor({460, 300});
  EXPECT_FALSE(r.input.dragging());
  EXPECT_GT(glm::length(r.eyeDirection() - before), 0.1f);
  r.input.mouseButton(MouseButton::Left, false, {});
}

TEST(Input, CtrlLeftDragGrabsUntilRelease) {
  Rig r;
  const glm::vec3 before = r.eyeDirection();
  r.input.mouseButton(MouseButton::Left, true, {.ctrl = true});
  EXPECT_TRUE(r.input.dragging());
  r.input.cursor({500, 320});
  EXPECT_EQ(r.eyeDirection(), before);  // dragging the body leaves the camera alone
  r.input.mouseButton(MouseButton::Left, false, {.ctrl = true});
  EXPECT_FALSE(r.input.dragging());
}

TEST(Input, DragModeMakesPlainLeftDragGrab) {
  Rig r;
  r.input.key(Key::D);
  EXPECT_TRUE(r.input.dragMode);
  r.input.mouseButton(MouseButton::Left, true, {});
  EXPECT_TRUE(r.input.dragging());
}

TEST(Input, ShiftOrMiddleDragPans) {
  for (bool middle : {false, true}) {
    Rig r;
    const glm::vec3 target = r.camera.target();
    r.input.mouseButton(middle ? MouseButton::Middle : MouseButton::Left, true, {.shift = !middle});
    r.input.cursor({450, 330});
    EXPECT_GT(glm::length(r.camera.target() - target), 0.0f);
  }
}

TEST(Input, PressesOverThePanelsAreIgnoredButReleasesAreNot) {
  Rig r;
  r.input.mouseButton(MouseButton::Left, true, {.ctrl = true}, true);
  EXPECT_FALSE(r.input.dragging());
  r.input.mouseButton(MouseButton::Left, true, {.ctrl = true});
  r.input.mouseButton(MouseButton::Left, false, {}, true);
  EXPECT_FALSE(r.input.dragging());
}

TEST(Input, KeysBecomeOneShotCommands) {
  Rig r;
  for (Key k : {Key::Space, Key::S, Key::R, Key::F, Key::P, Key::Escape}) r.input.key(k);
  const Commands c = r.input.takeCommands();
  EXPECT_TRUE(c.togglePause && c.singleStep && c.reset && c.fit && c.screenshot && c.quit);
  const Commands again = r.input.takeCommands();
  EXPECT_FALSE(again.togglePause || again.singleStep || again.reset || again.fit || again.screenshot || again.quit);
  r.input.key(Key::F12);
  EXPECT_TRUE(r.input.takeCommands().screenshot);
  const bool perspective = r.camera.perspective();
  r.input.key(Key::O);
  EXPECT_NE(r.camera.perspective(), perspective);
}
