#pragma once
// OrbitCamera: the viewer's camera state (orbit about a target, pan, zoom, fit, perspective or
// orthographic), turned into the renderer's render::Camera by camera(). Angles in radians, lengths
// in world units (m). Pixel coordinates: origin at the top-left of the viewport, y down (GLFW's).
#include "render/camera.h"

#include <glm/glm.hpp>

namespace mfem::app {

struct Ray {
  glm::vec3 origin;  // world
  glm::vec3 dir;     // world, unit length
};

class OrbitCamera {
 public:
  // Looks at the box [lo, hi] from above its broad side (the +z or +x side), whole box visible.
  void fit(const glm::vec3& lo, const glm::vec3& hi);
  void orbit(glm::vec2 pixels);                       // drag in pixels: yaw with x, pitch with y
  void pan(glm::vec2 pixels, glm::ivec2 viewport);    // moves the target with the cursor
  void zoom(float wheelSteps);                        // > 0 moves closer; each step ~ kZoomStep
  void setPerspective(bool on) { perspective_ = on; }
  bool perspective() const { return perspective_; }
  float distance() const { return distance_; }
  const glm::vec3& target() const { return target_; }

  render::Camera camera(glm::ivec2 viewport) const;
  // Ray through pixel (x, y) (top-left origin) of the viewport, from the eye (perspective) or
  // from the near plane along the view direction (orthographic).
  Ray ray(glm::vec2 pixel, glm::ivec2 viewport) const;

  static constexpr float kOrbitSpeed = 0.008f;  // radians per pixel
  static constexpr float kZoomStep = 1.15f;     // distance factor per wheel step
  static constexpr float kFovY = 0.7f;          // radians

 private:
  glm::vec3 eye() const;
  float halfHeight() const;  // visible half-height at the target, world units

  glm::vec3 target_{0.0f};
  float yaw_ = 0.6f, pitch_ = 0.35f;  // radians; pitch in (-pi/2, pi/2)
  float distance_ = 1.0f;
  float radius_ = 1.0f;               // bounding radius of the fitted box (near/far planes)
  bool perspective_ = true;
};

}  // namespace mfem::app
