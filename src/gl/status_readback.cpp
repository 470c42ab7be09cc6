#include "gl/status_readback.h"

#include <algorithm>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

namespace mfem::gl {

namespace {
constexpr GLbitfield kMapFlags = GL_MAP_READ_BIT | GL_MAP_PERSISTENT_BIT | GL_MAP_COHERENT_BIT;
}

StatusReadback::StatusReadback(std::size_t words, const char* label)
    : count_(words),
      staging_(GLsizeiptr(std::max<std::size_t>(words, 1) * sizeof(std::uint32_t)),
               std::vector<std::uint32_t>(std::max<std::size_t>(words, 1), 0u).data(), kMapFlags) {
  if (words == 0) throw std::invalid_argument(std::string("StatusReadback ") + label + ": no words");
  staging_.label(label);
  mapped_ = static_cast<const std::uint32_t*>(
      glMapNamedBufferRange(staging_.id(), 0, GLsizeiptr(words * sizeof(std::uint32_t)), kMapFlags));
  if (!mapped_) throw std::runtime_error(std::string("StatusReadback ") + label + ": cannot map the staging buffer");
}

StatusReadback::~StatusReadback() {
  if (fence_) glDeleteSync(fence_);
  if (staging_) glUnmapNamedBuffer(staging_.id());
}

bool StatusReadback::request(const Buffer& source, GLintptr offset) {
  if (fence_) return false;
  if (offset < 0 || offset + GLsizeiptr(count_ * sizeof(std::uint32_t)) > source.size())
    throw std::invalid_argument("StatusReadback::request: the words lie outside the source buffer");
  glCopyNamedBufferSubData(source.id(), staging_.id(), offset, 0, GLsizeiptr(count_ * sizeof(std::uint32_t)));
  fence_ = glFenceSync(GL_SYNC_GPU_COMMANDS_COMPLETE, 0);
  glFlush();  // so the fence can signal without anyone waiting on it
  return true;
}

bool StatusReadback::poll(bool wait) {
  if (!fence_) return false;
  constexpr GLuint64 kWaitNs = 1'000'000'000;  // per try, when waiting
  GLenum r = glClientWaitSync(fence_, wait ? GL_SYNC_FLUSH_COMMANDS_BIT : 0, wait ? kWaitNs : 0);
  while (wait && r == GL_TIMEOUT_EXPIRED) r = glClientWaitSync(fence_, 0, kWaitNs);
  if (r != GL_ALREADY_SIGNALED && r != GL_CONDITION_SATISFIED) return false;
  glDeleteSync(std::exchange(fence_, nullptr));
  return true;
}

void StatusReadback::forget() {
  if (fence_) glDeleteSync(std::exchange(fence_, nullptr));
}

}  // namespace mfem::gl
