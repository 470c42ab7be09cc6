// GrabMarker: the grabbed point and the drag target land where they project, in their colours,
// read from the pick record on the GPU; nothing is drawn while the record says "not found".
#include "gl_fixture.h"
#include "render/grab_marker.h"
#include "render/offscreen.h"
#include "sim/gpu/records.h"

#include <cstdint>
#include <vector>

using namespace mfem;
using namespace mfem::render;

namespace {

constexpr int kSize = 96;

glm::ivec2 pixelOf(const Camera& camera, const glm::vec3& world) {
  const glm::vec4 clip = camera.projection * camera.view * glm::vec4(world, 1.0f);
  const glm::vec2 ndc = glm::vec2(clip) / clip.w;
  return glm::ivec2((ndc * 0.5f + 0.5f) * float(kSize));
}

class GrabMarkerTest : public test::GlTest {};

}  // namespace

TEST_F(GrabMarkerTest, DrawsTheGrabbedPointAndTheTargetFromThePickRecord) {
  const Camera camera = lookAt({0, 0, 5}, {0, 0, 0}, {0, 1, 0}, {kSize, kSize}, {true, 0.8f}, 0.5f, 20.0f);
  const std::vector<glm::vec4> positions = {{-1, 0, 0, 1}, {0.8f, -0.6f, 0, 1}, {0, 1, 0, 1}};
  const gl::Buffer positionBuffer(GLsizeiptr(positions.size() * sizeof(glm::vec4)), positions.data(), 0);
  const glm::vec3 origin(0, 0, 5), direction = glm::normalize(glm::vec3(-0.1f, 0.15f, -1.0f));
  const float depth = 4.0f;
  const glm::vec3 target = origin + direction * depth;
  OffscreenTarget image(kSize, kSize, GL_RGBA32F);
  GrabMarker marker;
  GrabMarkerStyle style;
  const auto colourAt = [&](const std::vector<glm::vec4>& pixels, glm::ivec2 p) {
    return pixels[std::size_t(p.y * kSize + p.x)];
  };
  for (const std::uint32_t found : {1u, 0u}) {
    // index: the simulation point dragged (not drawn); shown: the drawn vertex it carries
    const sim::gpu::PickRecord record{.distanceBits = 0, .index = 7, .depth = depth, .found = found, .shown = 1};
    const gl::Buffer pick(GLsizeiptr(sizeof(record)), &record, 0);
    image.bind();
    glClearColor(0, 0, 0, 0);
    glClear(GL_COLOR_BUFFER_BIT);
    marker.draw(camera, positionBuffer, pick, origin, direction, style);
    const std::vector<glm::vec4> pixels = image.readFloat();
    const glm::vec4 atPoint = colourAt(pixels, pixelOf(camera, glm::vec3(positions[1])));
    const glm::vec4 atTarget = colourAt(pixels, pixelOf(camera, target));
    if (found == 1u) {
      EXPECT_NEAR(glm::distance(atPoint, style.grabbed), 0.0f, 1e-3f);
      EXPECT_NEAR(glm::distance(atTarget, style.target), 0.0f, 1e-3f);
      // the pull line: the midpoint is lit
      const glm::ivec2 mid = (pixelOf(camera, glm::vec3(positions[1])) + pixelOf(camera, target)) / 2;
      EXPECT_GT(colourAt(pixels, mid).a, 0.5f);
    } else {
      int lit = 0;
      for (const glm::vec4& p : pixels) lit += p.a > 0.0f ? 1 : 0;
      EXPECT_EQ(lit, 0) << "nothing grabbed, nothing drawn";
    }
  }
}
