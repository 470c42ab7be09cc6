#include "render/grab_marker.h"

#include "gl/shader.h"
#include "render/renderer.h"
#include "render/renderer_gpu.h"
#include "sim/gpu/records.h"

namespace mfem::render {

GrabMarker::GrabMarker()
    : program_(gl::buildProgram({{GL_VERTEX_SHADER, "render/grab_marker.vert"},
                                 {GL_FRAGMENT_SHADER, "render/grab_marker.frag"}})),
      vao_(gl::VertexArray::create()),
      view_(program_.uniform("view")),
      projection_(program_.uniform("projection")),
      origin_(program_.uniform("rayOrigin")),
      direction_(program_.uniform("rayDirection")),
      pointSize_(program_.uniform("pointSize")),
      grabbedColour_(program_.uniform("grabbedColour")),
      targetColour_(program_.uniform("targetColour")),
      drawingPoints_(program_.uniform("drawingPoints")) {}

void GrabMarker::draw(const Camera& camera, const gl::Buffer& positions, const gl::Buffer& pickRecord,
                      const glm::vec3& rayOrigin, const glm::vec3& rayDirection, const GrabMarkerStyle& style) {
  // Re-attached every draw (cheap): a buffer name freed and reused by GL would otherwise leave the
  // view on the deleted buffer.
  glTextureBuffer(positionView_.id(), GL_RGBA32F, positions.id());
  glTextureBufferRange(recordView_.id(), GL_RGBA32UI, pickRecord.id(), 0, GLsizeiptr(sizeof(sim::gpu::PickRecord)));
  const GLuint p = program_.id();
  glProgramUniformMatrix4fv(p, view_, 1, GL_FALSE, &camera.view[0][0]);
  glProgramUniformMatrix4fv(p, projection_, 1, GL_FALSE, &camera.projection[0][0]);
  glProgramUniform3fv(p, origin_, 1, &rayOrigin[0]);
  glProgramUniform3fv(p, direction_, 1, &rayDirection[0]);
  glProgramUniform1f(p, pointSize_, style.pointSize);
  glProgramUniform4fv(p, grabbedColour_, 1, &style.grabbed[0]);
  glProgramUniform4fv(p, targetColour_, 1, &style.target[0]);
  glUseProgram(p);
  glBindTextureUnit(unit::kPosition, positionView_.id());
  glBindTextureUnit(unit::kPick, recordView_.id());
  glBindVertexArray(vao_.id());
  glDisable(GL_DEPTH_TEST);
  glDisable(GL_CULL_FACE);
  glEnable(GL_BLEND);
  glBlendFunc(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA);
  glLineWidth(1.0f);
  glProgramUniform1i(p, drawingPoints_, 0);
  glDrawArrays(GL_LINES, 0, 2);
  glEnable(GL_PROGRAM_POINT_SIZE);
  glProgramUniform1i(p, drawingPoints_, 1);
  glDrawArrays(GL_POINTS, 0, 2);
  glDisable(GL_PROGRAM_POINT_SIZE);
  glDisable(GL_BLEND);
  glBindVertexArray(0);
}

}  // namespace mfem::render
