// The scripted drag: mouse events go into the same InputController the window feeds, the frames
// run through the same simulateFrame / drawFrame the window loop calls, and no GL call during
// those frames reads GPU memory back.
#include "app/input.h"
#include "app/paths.h"
#include "app/session.h"
#include "app/viewer.h"
#include "gl_fixture.h"
#include "readback_counter.h"

using namespace mfem;

namespace {

constexpr glm::ivec2 kViewport{256, 256};

glm::vec2 toPixel(const render::Camera& c, const glm::dvec3& p) {
  const glm::vec4 clip = c.projection * c.view * glm::vec4(glm::vec3(p), 1.0f);
  const glm::vec2 ndc = glm::vec2(clip) / clip.w;
  return {(ndc.x + 1.0f) * 0.5f * float(kViewport.x), (1.0f - ndc.y) * 0.5f * float(kViewport.y)};
}

// Distance of p from the ray, m.
double offRay(const app::Ray& ray, const glm::dvec3& p) {
  const glm::dvec3 d = p - glm::dvec3(ray.origin), dir(ray.dir);
  return glm::length(d - glm::dot(d, dir) * dir);
}

class ScriptedDrag : public test::GlTest, public ::testing::WithParamInterface<app::Backend> {};
class ReadbackCounter : public test::GlTest {};

}  // namespace

TEST_F(ReadbackCounter, SeesEveryReadbackWhileArmed) {  // positive control for the wrappers below
  gl::Buffer buffer(16, nullptr);
  float data[4];
  unsigned char pixel[4];
  test::ReadbackWatch watch;
  glGetNamedBufferSubData(buffer.id(), 0, 16, data);
  glReadPixels(0, 0, 1, 1, GL_RGBA, GL_UNSIGNED_BYTE, pixel);
  glFinish();
  EXPECT_EQ(test::ReadbackCounter::get().total(), 3);
}

TEST_P(ScriptedDrag, GrabbedPointFollowsTheCursorWithoutReadback) {
  // The beam, clamped at z = 0, without gravity: only the drag can move it.
  app::Session session = app::openSession(app::dataDir() / "scenes" / "beam.json", GetParam(), {"gravity=[0,0,0]"});
  app::ViewerState state = app::initialState(session, app::Options{});
  app::OrbitCamera camera;
  app::InputController input(camera);
  const auto [lo, hi] = app::sceneBounds(session);
  camera.fit(lo, hi);
  input.setViewport(kViewport);

  // The free end's centre point (largest z, nearest the axis), and where it appears on screen.
  const auto& rest = session.input.mesh.position;
  std::size_t tip = 0;
  const glm::dvec3 axis(0.5 * (lo.x + hi.x), 0.5 * (lo.y + hi.y), hi.z);
  for (std::size_t i = 0; i < rest.size(); ++i)
    if (glm::length(rest[i] - axis) < glm::length(rest[tip] - axis)) tip = i;
  const glm::vec2 start = toPixel(camera.camera(kViewport), rest[tip]);
  const glm::vec2 end = start + glm::vec2(0.0f, -30.0f);  // 30 pixels up the screen

  input.cursor(start);
  input.mouseButton(app::MouseButton::Left, true, {.ctrl = true});
  ASSERT_TRUE(input.dragging());
  {
    test::ReadbackWatch watch;
    for (int frame = 0; frame < 40; ++frame) {
      if (frame == 1) input.cursor(end);
      app::simulateFrame(*session.simulation, state.settings, input, true);
      context().bindFramebuffer();
      app::drawFrame(session, camera.camera(kViewport), state);
    }
    for (const auto& [name, count] : test::ReadbackCounter::get().calls) ADD_FAILURE() << name << " x" << count;
  }
  const std::vector<glm::dvec3> x = session.simulation->readPositions();
  const app::Ray target = input.cursorRay();
  // Closer to the cursor ray than it started, by at least half the way (the drag spring pulls hard).
  EXPECT_LT(offRay(target, x[tip]), 0.5 * offRay(target, rest[tip]));
  EXPECT_GT(x[tip].y - rest[tip].y, 0.0);  // moved up, as the cursor did
  input.mouseButton(app::MouseButton::Left, false, {});
  app::simulateFrame(*session.simulation, state.settings, input, true);  // releases without error
}

INSTANTIATE_TEST_SUITE_P(Backends, ScriptedDrag, ::testing::Values(app::Backend::Gpu, app::Backend::Cpu),
                         [](const auto& info) { return std::string(app::toString(info.param)); });
