#include "sim/gpu/picker.h"

#include "gl/shader.h"
#include "sim/gpu/layout.h"

#include <array>
#include <bit>

namespace mfem::sim::gpu {
namespace {
using Record = std::array<std::uint32_t, 12>;  // three RGBA32UI texels (picker.h)
}

Picker::Picker()
    : program_(gl::buildProgram({{GL_COMPUTE_SHADER, "sim/pick.comp"}})),
      origin_(program_.uniform("rayOrigin")),
      direction_(program_.uniform("rayDirection")),
      count_(program_.uniform("count")),
      stage_(program_.uniform("stage")),
      maxDistance_(program_.uniform("maxDistance")),
      record_(GLsizeiptr(sizeof(Record)), nullptr) {
  record_.label("pick.record");
  view_ = gl::Texture::bufferView(record_, GL_RGBA32UI);
  clear();
}

void Picker::clear() const {
  const Record r{layout::kPickNone, layout::kPickNone, 0u, 0u};  // offset and centroid 0
  glNamedBufferSubData(record_.id(), 0, sizeof(r), r.data());
}

void Picker::set(std::uint32_t index, float depth, bool newGrab) const {
  const Record r{0u, index, std::bit_cast<std::uint32_t>(depth), 1u};  // offset 0: taken anew
  glNamedBufferSubData(record_.id(), 0, GLsizeiptr((newGrab ? 8 : 4) * sizeof(std::uint32_t)), r.data());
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
