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
  const PickRecord r{.distanceBits = 0, .index = index, .depth = depth, .found = 1};  // offset unset: taken anew
  const std::size_t bytes = newGrab ? offsetof(PickRecord, centre) : kPickHitBytes;
  glNamedBufferSubData(record_.id(), 0, GLsizeiptr(bytes), &r);
}

void Picker::find(const PointState& read, GLsizei count, const glm::vec3& origin, const glm::vec3& direction,
                  float maxDistance) const {
  clear();
  const GLuint p = program_.id();
  glProgramUniform1f(p, maxDistance_, maxDistance);
  glProgramUniform3f(p, origin_, origin.x, origin.y, origin.z);
  glProgramUniform3f(p, direction_, direction.x, direction.y, direction.z);
  glProgramUniform1i(p, count_, count);
  glUseProgram(p);
  glBindTextureUnit(layout::kUnitPosition, read.positionView.id());
  glBindBufferBase(GL_SHADER_STORAGE_BUFFER, layout::kSsboPick, record_.id());
  const GLuint groups = GLuint((count + layout::kComputeGroup - 1) / layout::kComputeGroup);
  for (int stage = 0; stage < 3; ++stage) {
    glProgramUniform1i(p, stage_, stage);
    glDispatchCompute(stage == 2 ? 1 : groups, 1, 1);
    glMemoryBarrier(GL_SHADER_STORAGE_BARRIER_BIT | GL_TEXTURE_FETCH_BARRIER_BIT);
  }
  glBindBufferBase(GL_SHADER_STORAGE_BUFFER, layout::kSsboPick, 0);
}

}  // namespace mfem::sim::gpu
