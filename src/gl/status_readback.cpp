#include "gl/status_readback.h"

#include <utility>

namespace mfem::gl {

namespace {
constexpr GLbitfield kMapFlags = GL_MAP_READ_BIT | GL_MAP_PERSISTENT_BIT | GL_MAP_COHERENT_BIT;
}

StatusReadback::StatusReadback(std::size_t words, const char* label)
    : count_(words), staging_(GLsizeiptr(words * sizeof(std::uint32_t)), nullptr, kMapFlags) {
  staging_.label(label);
  const std::uint32_t zero = 0;
  glClearNamedBufferData(staging_.id(), GL_R32UI, GL_RED_INTEGER, GL_UNSIGNED_INT, &zero);
  mapped_ = static_cast<const std::uint32_t*>(
      glMapNamedBufferRange(staging_.id(), 0, GLsizeiptr(words * sizeof(std::uint32_t)), kMapFlags));
}

StatusReadback::~StatusReadback() {
  if (fence_) glDeleteSync(fence_);
  if (staging_) glUnmapNamedBuffer(staging_.id());
}

bool StatusReadback::request(const Buffer& source, GLintptr offset) {
  if (fence_) return false;
  glCopyNamedBufferSubData(source.id(), staging_.id(), offset, 0, GLsizeiptr(count_ * sizeof(std::uint32_t)));
  fence_ = glFenceSync(GL_SYNC_GPU_COMMANDS_COMPLETE, 0);
  glFlush();  // so the fence can signal without anyone waiting on it
  return true;
}

bool StatusReadback::poll() {
  if (!fence_) return false;
  const GLenum r = glClientWaitSync(fence_, 0, 0);
  if (r != GL_ALREADY_SIGNALED && r != GL_CONDITION_SATISFIED) return false;
  glDeleteSync(std::exchange(fence_, nullptr));
  return true;
}

}  // namespace mfem::gl
