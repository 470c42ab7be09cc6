#include "render/camera.h"

#include <glm/gtc/matrix_transform.hpp>

#include <cmath>
#include <stdexcept>

namespace mfem::render {

Camera lookAt(const glm::vec3& eye, const glm::vec3& target, const glm::vec3& up, glm::ivec2 viewport,
              const CameraLens& lens, float nearPlane, float farPlane, float orthoHalf) {
  if (glm::length(target - eye) <= 0.0f) throw std::invalid_argument("lookAt: eye == target");
  if (!(nearPlane > 0.0f && nearPlane < farPlane))
    throw std::invalid_argument("lookAt: need 0 < near < far");
  if (viewport.x <= 0 || viewport.y <= 0) throw std::invalid_argument("lookAt: empty viewport");
  glm::vec3 upVector = up;
  const glm::vec3 forward = glm::normalize(target - eye);
  if (glm::length(glm::cross(forward, upVector)) < 1e-4f)  // up parallel to the view: pick another
    upVector = std::abs(forward.y) < 0.9f ? glm::vec3(0, 1, 0) : glm::vec3(1, 0, 0);
  Camera camera;
  camera.view = glm::lookAt(eye, target, upVector);
  camera.viewport = viewport;
  camera.perspective = lens.perspective;
  const float aspect = float(viewport.x) / float(viewport.y);
  if (lens.perspective) {
    camera.projection = glm::perspective(lens.fovY, aspect, nearPlane, farPlane);
  } else {
    camera.projection =
        glm::ortho(-orthoHalf * aspect, orthoHalf * aspect, -orthoHalf, orthoHalf, nearPlane, farPlane);
  }
  return camera;
}

Camera fitToBounds(const glm::vec3& lo, const glm::vec3& hi, const glm::vec3& direction,
                   glm::ivec2 viewport, const CameraLens& lens) {
  if (glm::length(direction) <= 0.0f) throw std::invalid_argument("fitToBounds: zero direction");
  const glm::vec3 centre = 0.5f * (lo + hi);
  const float radius = std::max(0.5f * glm::length(hi - lo), 1e-6f) * lens.margin;
  const float aspect = float(viewport.x) / float(std::max(viewport.y, 1));
  const float halfFov = 0.5f * lens.fovY * std::min(1.0f, aspect);
  const float distance = lens.perspective ? radius / std::sin(halfFov) : 3.0f * radius;
  const glm::vec3 eye = centre - glm::normalize(direction) * distance;
  const float nearPlane = std::max(distance - radius * 1.01f, 1e-3f * radius);
  return lookAt(eye, centre, {0, 1, 0}, viewport, lens, nearPlane, distance + radius * 1.01f,
                radius / std::min(1.0f, aspect));
}

}  // namespace mfem::render
