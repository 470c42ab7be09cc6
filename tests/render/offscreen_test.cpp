// Tests src/render/offscreen.cpp: a target gives back the framebuffer it replaced. In an EGL context
// without a surface framebuffer 0 is incomplete, so a target that left 0 bound (deleting a bound
// framebuffer does) would make every later draw fail, the simulation's transform-feedback passes too.
#include "gl_fixture.h"
#include "render/offscreen.h"

using namespace mfem;

namespace {

GLint binding(GLenum which) {
  GLint id = -1;
  glGetIntegerv(which, &id);
  return id;
}

}  // namespace

using OffscreenTest = test::GlTest;

TEST_F(OffscreenTest, DestroyedTargetRebindsTheFramebufferItReplaced) {
  const GLint before = binding(GL_DRAW_FRAMEBUFFER_BINDING);
  ASSERT_NE(before, 0) << "the fixture binds the context's own framebuffer";
  {
    const render::OffscreenTarget target(8, 8);
    target.bind();
    EXPECT_NE(binding(GL_DRAW_FRAMEBUFFER_BINDING), before);
    (void)target.readRgba8TopDown();
    EXPECT_NE(binding(GL_READ_FRAMEBUFFER_BINDING), before) << "a readback leaves the read binding as it found it (the target's)";
  }
  EXPECT_EQ(binding(GL_DRAW_FRAMEBUFFER_BINDING), before);
  EXPECT_EQ(binding(GL_READ_FRAMEBUFFER_BINDING), before);
  EXPECT_EQ(glCheckFramebufferStatus(GL_FRAMEBUFFER), GLenum(GL_FRAMEBUFFER_COMPLETE));
}

TEST_F(OffscreenTest, NestedTargetsUnwindInOrder) {
  const render::OffscreenTarget outer(8, 8);
  outer.bind();
  const GLint outerId = binding(GL_DRAW_FRAMEBUFFER_BINDING);
  {
    const render::OffscreenTarget inner(4, 4);
    inner.bind();
  }
  EXPECT_EQ(binding(GL_DRAW_FRAMEBUFFER_BINDING), outerId);
}
