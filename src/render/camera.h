#pragma once
// Camera for the renderer: a rigid view matrix (world -> eye, eye looks down -z, units kept) and an
// OpenGL projection (eye -> clip). The HAPT pass measures chord lengths in eye space, so `view`
// must be a rotation + translation (no scale): lookAt / fitToBounds always build one.
#include <glm/glm.hpp>

namespace mfem::render {

struct Camera {
  glm::mat4 view{1.0f};        // world -> eye, rigid
  glm::mat4 projection{1.0f};  // eye -> clip (glm::perspective or glm::ortho)
  glm::ivec2 viewport{256, 256};  // pixels; draw() sets glViewport(0, 0, x, y)
  bool perspective = true;     // projection is perspective (w = -z_eye) rather than orthographic
};

struct CameraLens {
  bool perspective = true;
  float fovY = 0.7f;      // radians, perspective only
  float margin = 1.05f;   // fitToBounds: bounding sphere radius multiplier
};

// eye -> target, `up` roughly up; near/far in world units (> 0); orthographic half-height `orthoHalf`
// (used when !lens.perspective). Throws std::invalid_argument for eye == target or near >= far.
Camera lookAt(const glm::vec3& eye, const glm::vec3& target, const glm::vec3& up, glm::ivec2 viewport,
              const CameraLens& lens, float nearPlane, float farPlane, float orthoHalf = 1.0f);

// Looks along `direction` (need not be unit, non-zero) at the bounding sphere of [lo, hi] so that
// the whole box is visible with lens.margin to spare, near/far planes enclosing it.
Camera fitToBounds(const glm::vec3& lo, const glm::vec3& hi, const glm::vec3& direction,
                   glm::ivec2 viewport, const CameraLens& lens = {});

}  // namespace mfem::render
