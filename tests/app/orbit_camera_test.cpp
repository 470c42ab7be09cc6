#include "app/orbit_camera.h"

#include <gtest/gtest.h>

using namespace mfem::app;

namespace {
constexpr glm::ivec2 kViewport{800, 600};
glm::vec3 toNdc(const mfem::render::Camera& c, const glm::vec3& p) {
  const glm::vec4 clip = c.projection * c.view * glm::vec4(p, 1.0f);
  return glm::vec3(clip) / clip.w;
}
}  // namespace

TEST(OrbitCamera, FitShowsEveryCornerOfTheBox) {
  for (bool perspective : {true, false}) {
    OrbitCamera camera;
    camera.setPerspective(perspective);
    const glm::vec3 lo(-1.0f, 2.0f, -3.0f), hi(4.0f, 3.0f, 0.5f);
    camera.fit(lo, hi);
    camera.orbit({123.0f, -45.0f});
    const auto c = camera.camera(kViewport);
    for (int k = 0; k < 8; ++k) {
      const glm::vec3 corner((k & 1) ? hi.x : lo.x, (k & 2) ? hi.y : lo.y, (k & 4) ? hi.z : lo.z);
      const glm::vec3 ndc = toNdc(c, corner);
      EXPECT_LT(glm::abs(ndc.x), 1.0f) << k;
      EXPECT_LT(glm::abs(ndc.y), 1.0f) << k;
      EXPECT_LT(glm::abs(ndc.z), 1.0f) << k;  // between near and far
    }
  }
}

TEST(OrbitCamera, RayThroughTheCentrePassesTheTarget) {
  constexpr float kTolerance = 1e-4f;  // float unprojection of a unit-sized scene
  for (bool perspective : {true, false}) {
    OrbitCamera camera;
    camera.setPerspective(perspective);
    camera.fit({-1, -1, -1}, {1, 1, 1});
    camera.orbit({40.0f, 25.0f});
    const Ray ray = camera.ray({400.0f, 300.0f}, kViewport);
    const glm::vec3 toTarget = camera.target() - ray.origin;
    const float offAxis = glm::length(toTarget - glm::dot(toTarget, ray.dir) * ray.dir);
    EXPECT_LT(offAxis, kTolerance);
    EXPECT_NEAR(glm::length(ray.dir), 1.0f, kTolerance);
  }
}

TEST(OrbitCamera, RayOfAProjectedPointHitsIt) {
  constexpr float kTolerance = 1e-3f;  // pixel -> NDC -> world round trip in float
  OrbitCamera camera;
  camera.fit({-1, -1, -1}, {1, 1, 1});
  const glm::vec3 p(0.3f, -0.4f, 0.2f);
  const glm::vec3 ndc = toNdc(camera.camera(kViewport), p);
  const glm::vec2 pixel((ndc.x + 1.0f) * 0.5f * kViewport.x, (1.0f - ndc.y) * 0.5f * kViewport.y);
  const Ray ray = camera.ray(pixel, kViewport);
  const glm::vec3 d = p - ray.origin;
  EXPECT_LT(glm::length(d - glm::dot(d, ray.dir) * ray.dir), kTolerance);
}

TEST(OrbitCamera, ZoomInMovesCloserAndPanMovesTheTarget) {
  OrbitCamera camera;
  camera.fit({-1, -1, -1}, {1, 1, 1});
  const float before = camera.distance();
  camera.zoom(2.0f);
  EXPECT_LT(camera.distance(), before);
  const glm::vec3 target = camera.target();
  camera.pan({50.0f, 0.0f}, kViewport);
  EXPECT_GT(glm::length(camera.target() - target), 0.0f);
}
