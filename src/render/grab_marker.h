#pragma once
// GrabMarker: draws what the user holds while dragging, the grabbed point (its current, deformed
// position) and the drag target (the mouse ray at the grab depth) with the pull line between them,
// on top of the image (no depth test: the volume has no depth). Both come from the solver's pick
// record on the GPU (sim::gpu::PickRecord in sim/gpu/records.h: shown, depth and found; the CPU
// backend uploads the same record), so nothing is read back. Nothing is
// drawn while found = 0. Needs a current GL 4.5 context; the target is the bound draw framebuffer.
#include "gl/handles.h"
#include "render/camera.h"

#include <glm/glm.hpp>

namespace mfem::render {

struct GrabMarkerStyle {
  glm::vec4 grabbed{1.0f, 0.85f, 0.1f, 1.0f};  // yellow
  glm::vec4 target{0.1f, 0.85f, 1.0f, 1.0f};   // cyan
  float pointSize = 12.0f;                      // pixels
};

class GrabMarker {
 public:
  GrabMarker();  // throws gl::ShaderError
  // positions: #V vec4 (the renderer's input, which record.shown indexes); pickRecord: a PickRecord;
  // rayOrigin / rayDirection (unit): the current mouse ray, world metres.
  void draw(const Camera& camera, const gl::Buffer& positions, const gl::Buffer& pickRecord, const glm::vec3& rayOrigin,
            const glm::vec3& rayDirection, const GrabMarkerStyle& style = {});

 private:
  gl::Program program_;
  gl::Texture positionView_{GL_TEXTURE_BUFFER}, recordView_{GL_TEXTURE_BUFFER};
  gl::VertexArray vao_;
  GLint view_, projection_, origin_, direction_, pointSize_, grabbedColour_, targetColour_, drawingPoints_;
};

}  // namespace mfem::render
