#include "sim/gpu/picker.h"

#include "gl/shader.h"
#include "sim/gpu/layout.h"
#include "sim/gpu/records.h"

#include <cstddef>

namespace mfem::sim::gpu {

Picker::Picker()
    : program_(gl::buildProgram({{GL_COMPUTE_SHADER, "sim/pick.comp"}})),
      origin_(program_.uniform("rayOrigin")),
      direction_(program_.uniform("rayDirection")),
      count_(program_.uniform("count")),
      stage_(program_.uniform("stage")),
      maxDistance_(program_.uniform("maxDistance")),
      carried_(program_.uniform("carried")),
      record_(GLsizeiptr(sizeof(PickRecord)), nullptr) {
  record_.label("pick.record");
  view_ = gl::Texture::bufferView(record_, GL_RGBA32UI);
  clear();
}

void Picker::clear() const {
  const PickRecord r{};
  glNamedBufferSubData(record_.id(), 0, sizeof(r), &r);
}

void Picker::set(std::uint32_t index, float depth, bool newGrab) const {
  // A new grab clears the offset (taken anew); centre is rewritten before FORCE reads it.
  const PickRecord r{.distanceBits = 0, .index = index, .depth = depth, .found = 1, .shown = index};
  const std::size_t bytes = newGrab ? sizeof(PickRecord) : kPickHitBytes;
  glNamedBufferSubData(record_.id(), 0, GLsizeiptr(bytes), &r);
}

void Picker::find(const gl::Texture& searched, GLsizei count, const glm::vec3& origin, const glm::vec3& direction,
                  float maxDistance, const gl::Texture* carrier, const gl::Texture* simulation) const {
  clear();
  const GLuint p = program_.id();
  glProgramUniform1f(p, maxDistance_, maxDistance);
  glProgramUniform3f(p, origin_, origin.x, origin.y, origin.z);
  glProgramUniform3f(p, direction_, direction.x, direction.y, direction.z);
  glProgramUniform1i(p, count_, count);
  glProgramUniform1i(p, carried_, carrier ? 1 : 0);
  glUseProgram(p);
  glBindTextureUnit(layout::kUnitPosition, searched.id());
  if (carrier) {
    glBindTextureUnit(layout::kUnitPickCarrier, carrier->id());
    glBindTextureUnit(layout::kUnitPickSimulation, simulation->id());
  }
  glBindBufferBase(GL_SHADER_STORAGE_BUFFER, layout::kSsboPick, record_.id());
  const GLuint groups = GLuint((count + layout::kComputeGroup - 1) / layout::kComputeGroup);
  for (int stage = 0; stage < 3; ++stage) {
    glProgramUniform1i(p, stage_, stage);
    glDispatchCompute(stage == 2 ? 1 : groups, 1, 1);
    glMemoryBarrier(GL_SHADER_STORAGE_BARRIER_BIT | GL_TEXTURE_FETCH_BARRIER_BIT);
  }
  glBindBufferBase(GL_SHADER_STORAGE_BUFFER, layout::kSsboPick, 0);
  if (carrier) {
    glBindTextureUnit(layout::kUnitPickCarrier, 0);
    glBindTextureUnit(layout::kUnitPickSimulation, 0);
  }
}

}  // namespace mfem::sim::gpu
