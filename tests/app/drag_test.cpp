// The scripted drag: mouse events go into the same InputController the window feeds, the frames
// run through the same simulateFrame / drawFrame the window loop calls, and no GL call during
// those frames reads GPU memory back.
#include "app/cpu_simulation.h"
#include "app/gpu_simulation.h"
#include "app/input.h"
#include "app/paths.h"
#include "app/session.h"
#include "app/viewer.h"
#include "gl_fixture.h"
#include "readback_counter.h"

using namespace mfem;

namespace {

constexpr glm::ivec2 kViewport{256, 256};
constexpr int kFrames = 60;  // 1 s of simulated time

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

// The point the solver grabbed (read back after the frames, outside the watched span).
std::uint32_t grabbedPoint(app::Simulation& simulation) {
  if (auto* cpu = dynamic_cast<app::CpuSimulation*>(&simulation)) return cpu->solver().pickedPoint().value_or(~0u);
  return dynamic_cast<app::GpuSimulation&>(simulation).solver().readPickedPoint();
}

// The window loop's pieces without a window: beam.json's session, the viewer state, the camera
// fitted to the scene and the input controller at kViewport.
struct Viewer {
  Viewer(app::Backend backend, const std::vector<std::string>& overrides)
      : session(app::openSession(app::dataDir() / "scenes" / "beam.json", backend, overrides)),
        state(app::initialState(session, app::Options{})),
        input(camera) {
    const auto [lo, hi] = app::sceneBounds(session);
    camera.fit(lo, hi);
    input.setViewport(kViewport);
  }
  // One frame as the window loop runs it: simulate, then draw into the context's framebuffer.
  void frame(const gl::HeadlessContext& context) {
    app::simulateFrame(*session.simulation, state.settings, state.maxSubstepsPerFrame, input, true);
    context.bindFramebuffer();
    app::drawFrame(session, camera.camera(kViewport), state, &input);
  }
  app::Session session;
  app::ViewerState state;
  app::OrbitCamera camera;
  app::InputController input;
};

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
  // The beam (0.3 x 0.3 x 1 m, clamped at z = 0) without gravity, so only the drag moves it; soft
  // enough that the drag spring wins over bending, damped near critically for the 20 rad/s drag
  // spring so it settles within the frames instead of swinging past the cursor.
  Viewer viewer(GetParam(), {"gravity=[0,0,0]", "material.E=5e4", "material.damping=30"});
  auto& [session, state, camera, input] = viewer;
  const auto [lo, hi] = app::sceneBounds(session);

  // A point of the free end (largest z, nearest the axis), and where it appears on screen.
  const auto& rest = session.input.mesh.position;
  std::size_t tip = 0;
  const glm::dvec3 axis(0.5 * (lo.x + hi.x), 0.5 * (lo.y + hi.y), hi.z);
  for (std::size_t i = 0; i < rest.size(); ++i)
    if (glm::length(rest[i] - axis) < glm::length(rest[tip] - axis)) tip = i;
  const glm::vec2 start = toPixel(camera.camera(kViewport), rest[tip]);
  const glm::vec2 end = start + glm::vec2(0.0f, -30.0f);  // 30 pixels up the screen

  // beam.json shows von Mises with the GPU range: the counted frames run the reduction pass and
  // its status readback too.
  ASSERT_TRUE(state.render.autoRange && state.scalar == app::ScalarChoice::VonMises);
  input.cursor(start);
  input.mouseButton(app::MouseButton::Left, true, {.ctrl = true});
  ASSERT_TRUE(input.dragging());
  {
    test::ReadbackWatch watch;
    for (int frame = 0; frame < kFrames; ++frame) {
      if (frame == 1) input.cursor(end);
      viewer.frame(context());
    }
    for (const auto& [name, count] : test::ReadbackCounter::get().calls) ADD_FAILURE() << name << " x" << count;
  }
  const std::vector<glm::dvec3> x = session.simulation->readPositions();
  const std::uint32_t grabbed = grabbedPoint(*session.simulation);
  ASSERT_LT(grabbed, x.size()) << "nothing was grabbed";
  EXPECT_LT(glm::length(rest[grabbed] - rest[tip]), 0.25 * glm::length(hi - lo)) << "grabbed far from the cursor";
  const app::Ray target = input.cursorRay();
  // At least half way from where it was to the cursor's ray, and upwards, as the cursor moved.
  EXPECT_LT(offRay(target, x[grabbed]), 0.5 * offRay(target, rest[grabbed]));
  EXPECT_GT(x[grabbed].y - rest[grabbed].y, 0.0);
  input.mouseButton(app::MouseButton::Left, false, {});
  app::simulateFrame(*session.simulation, state.settings, state.maxSubstepsPerFrame, input, true);  // releases without error
}

// Static simulation data: what the solvers upload once per precompute (GPU: the "static.*" buffers)
// or per settings change (CPU: nothing on GL; its per-frame state upload is "cpu.*").
int staticUploads() {
  int n = 0;
  for (const auto& [label, count] : test::ReadbackCounter::get().uploads)
    if (label.rfind("static.", 0) == 0) n += count;
  return n;
}

TEST_P(ScriptedDrag, UnchangedFrameUploadsNoStaticData) {
  Viewer viewer(GetParam(), {});
  const auto frame = [&] { viewer.frame(context()); };
  frame();  // the first frame may apply the viewer's own settings
  {
    test::ReadbackWatch watch;
    for (int f = 0; f < 3; ++f) frame();
    EXPECT_EQ(staticUploads(), 0) << "an unchanged frame re-uploaded static simulation data";
  }
  if (GetParam() != app::Backend::Gpu) return;
  viewer.state.settings.material.density *= 2.0;  // positive control: a density change uploads the masses
  test::ReadbackWatch watch;
  frame();
  EXPECT_GT(staticUploads(), 0);
}

TEST_P(ScriptedDrag, ResampledBodyDrawsAndDragsWithoutReadback) {
  // The beam simulated on about 400 points of its own (TetGen from its boundary) while the 189-vertex
  // mesh is drawn: the mapping pass runs in every drawn frame, and still nothing is read back.
  Viewer viewer(GetParam(), {"gravity=[0,0,0]", "material.E=5e4", "material.damping=30", "simulation.points=400"});
  auto& [session, state, camera, input] = viewer;
  ASSERT_EQ(session.simulation->renderVertexCount(), session.input.mesh.position.size());
  ASSERT_GT(session.simulation->pointCount(), session.input.mesh.position.size());
  const auto [lo, hi] = app::sceneBounds(session);
  const glm::vec2 start = toPixel(camera.camera(kViewport), glm::dvec3(0.5f * (lo + hi)) + glm::dvec3(0, 0, 0.45 * double(hi.z - lo.z)));
  input.cursor(start);
  input.mouseButton(app::MouseButton::Left, true, {.ctrl = true});
  {
    test::ReadbackWatch watch;
    for (int frame = 0; frame < kFrames / 2; ++frame) {
      if (frame == 1) input.cursor(start + glm::vec2(0.0f, -30.0f));
      viewer.frame(context());
    }
    for (const auto& [name, count] : test::ReadbackCounter::get().calls) ADD_FAILURE() << name << " x" << count;
  }
  // The drawn mesh moved with the simulation points (read back after the watched frames).
  const std::vector<glm::dvec3> x = session.simulation->readPositions();
  ASSERT_EQ(x.size(), session.input.mesh.position.size());
  double moved = 0.0;
  for (std::size_t v = 0; v < x.size(); ++v) moved = std::max(moved, glm::length(x[v] - session.input.mesh.position[v]));
  EXPECT_GT(moved, 1e-3 * glm::length(hi - lo)) << "the rendered mesh did not follow the drag";
}

INSTANTIATE_TEST_SUITE_P(Backends, ScriptedDrag, ::testing::Values(app::Backend::Gpu, app::Backend::Cpu),
                         [](const auto& info) { return std::string(app::toString(info.param)); });
