#include "app/orbit_camera.h"

#include <algorithm>
#include <cmath>

namespace mfem::app {
namespace {
constexpr float kMaxPitch = 1.55f;  // just short of pi/2, so the view never flips over the pole
constexpr float kFitMargin = 1.1f;  // bounding sphere radius multiplier when fitting
constexpr float kSideYaw = 0.6f;    // radians off the broad side's normal, so the view shows depth
constexpr float kSidePitch = 0.35f; // radians above the horizon
}  // namespace

void OrbitCamera::fit(const glm::vec3& lo, const glm::vec3& hi) {
  target_ = 0.5f * (lo + hi);
  radius_ = std::max(0.5f * glm::length(hi - lo), 1e-6f);
  distance_ = kFitMargin * radius_ / std::sin(0.5f * kFovY);
  // Look at the broad side: from +z (front-right) when the body is longest in x, from +x otherwise.
  const glm::vec3 extent = hi - lo;
  yaw_ = extent.z > extent.x ? 1.57f - kSideYaw : kSideYaw;
  pitch_ = kSidePitch;
}

void OrbitCamera::orbit(glm::vec2 pixels) {
  yaw_ -= kOrbitSpeed * pixels.x;
  pitch_ = std::clamp(pitch_ + kOrbitSpeed * pixels.y, -kMaxPitch, kMaxPitch);
}

void OrbitCamera::pan(glm::vec2 pixels, glm::ivec2 viewport) {
  const glm::mat4 view = camera(viewport).view;
  const glm::vec3 right(view[0][0], view[1][0], view[2][0]), up(view[0][1], view[1][1], view[2][1]);
  const float worldPerPixel = 2.0f * halfHeight() / float(std::max(viewport.y, 1));
  target_ += worldPerPixel * (-pixels.x * right + pixels.y * up);
}

void OrbitCamera::zoom(float wheelSteps) {
  distance_ = std::clamp(distance_ * std::pow(kZoomStep, -wheelSteps), 1e-3f * radius_, 1e3f * radius_);
}

glm::vec3 OrbitCamera::eye() const {
  const glm::vec3 dir(std::cos(pitch_) * std::sin(yaw_), std::sin(pitch_), std::cos(pitch_) * std::cos(yaw_));
  return target_ + distance_ * dir;
}

float OrbitCamera::halfHeight() const { return distance_ * std::tan(0.5f * kFovY); }

render::Camera OrbitCamera::camera(glm::ivec2 viewport) const {
  render::CameraLens lens;
  lens.perspective = perspective_;
  lens.fovY = kFovY;
  const float nearPlane = std::max(distance_ - 4.0f * radius_, 1e-3f * distance_);
  const float farPlane = distance_ + 4.0f * radius_;
  return render::lookAt(eye(), target_, {0.0f, 1.0f, 0.0f}, viewport, lens, nearPlane, farPlane, halfHeight());
}

Ray OrbitCamera::ray(glm::vec2 pixel, glm::ivec2 viewport) const {
  const render::Camera c = camera(viewport);
  const glm::mat4 inv = glm::inverse(c.projection * c.view);
  const glm::vec2 ndc(2.0f * pixel.x / float(viewport.x) - 1.0f, 1.0f - 2.0f * pixel.y / float(viewport.y));
  const glm::vec4 a = inv * glm::vec4(ndc, -1.0f, 1.0f), b = inv * glm::vec4(ndc, 1.0f, 1.0f);
  const glm::vec3 nearPoint = glm::vec3(a) / a.w, farPoint = glm::vec3(b) / b.w;
  return {nearPoint, glm::normalize(farPoint - nearPoint)};
}

}  // namespace mfem::app
