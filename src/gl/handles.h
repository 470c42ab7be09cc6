#pragma once
// Move-only RAII owners for every GL object the project creates (OpenGL 4.5 direct state access).
// Copying is deleted; a move zeroes the source, so each GL name has exactly one owner.
// All constructors need a current context; destruction deletes the name (0 is skipped).
#include "gl/gl.h"

#include <string_view>
#include <utility>

namespace mfem::gl {

template <class Traits>
class Handle {
 public:
  Handle() = default;
  explicit Handle(GLuint name) : name_(name) {}
  ~Handle() { reset(); }
  Handle(const Handle&) = delete;
  Handle& operator=(const Handle&) = delete;
  Handle(Handle&& other) noexcept : name_(std::exchange(other.name_, 0)) {}
  Handle& operator=(Handle&& other) noexcept {
    if (this != &other) {
      reset();
      name_ = std::exchange(other.name_, 0);
    }
    return *this;
  }
  GLuint id() const { return name_; }
  explicit operator bool() const { return name_ != 0; }
  void reset() {
    if (name_ != 0) Traits::destroy(name_);
    name_ = 0;
  }
  // Names the object in KHR_debug messages ("pong.position").
  void label(std::string_view text) const {
    glObjectLabel(Traits::kIdentifier, name_, GLsizei(text.size()), text.data());
  }

 private:
  GLuint name_ = 0;
};

namespace detail {
struct BufferTraits {
  static constexpr GLenum kIdentifier = GL_BUFFER;
  static void destroy(GLuint n) { glDeleteBuffers(1, &n); }
};
struct VertexArrayTraits {
  static constexpr GLenum kIdentifier = GL_VERTEX_ARRAY;
  static void destroy(GLuint n) { glDeleteVertexArrays(1, &n); }
};
struct TransformFeedbackTraits {
  static constexpr GLenum kIdentifier = GL_TRANSFORM_FEEDBACK;
  static void destroy(GLuint n) { glDeleteTransformFeedbacks(1, &n); }
};
struct TextureTraits {
  static constexpr GLenum kIdentifier = GL_TEXTURE;
  static void destroy(GLuint n) { glDeleteTextures(1, &n); }
};
struct FramebufferTraits {
  static constexpr GLenum kIdentifier = GL_FRAMEBUFFER;
  static void destroy(GLuint n) { glDeleteFramebuffers(1, &n); }
};
struct RenderbufferTraits {
  static constexpr GLenum kIdentifier = GL_RENDERBUFFER;
  static void destroy(GLuint n) { glDeleteRenderbuffers(1, &n); }
};
struct QueryTraits {
  static constexpr GLenum kIdentifier = GL_QUERY;
  static void destroy(GLuint n) { glDeleteQueries(1, &n); }
};
struct ProgramTraits {
  static constexpr GLenum kIdentifier = GL_PROGRAM;
  static void destroy(GLuint n) { glDeleteProgram(n); }
};
}  // namespace detail

class Buffer : public Handle<detail::BufferTraits> {
 public:
  Buffer() = default;
  // Immutable storage of `bytes` bytes (glNamedBufferStorage), optionally initialised from `data`.
  // flags: GL_DYNAMIC_STORAGE_BIT to allow glNamedBufferSubData updates.
  Buffer(GLsizeiptr bytes, const void* data, GLbitfield flags = GL_DYNAMIC_STORAGE_BIT);
  GLsizeiptr size() const { return size_; }

 private:
  GLsizeiptr size_ = 0;
};

struct VertexArray : Handle<detail::VertexArrayTraits> {
  using Handle::Handle;
  static VertexArray create();
};
struct TransformFeedback : Handle<detail::TransformFeedbackTraits> {
  using Handle::Handle;
  static TransformFeedback create();
};
struct Framebuffer : Handle<detail::FramebufferTraits> {
  using Handle::Handle;
  static Framebuffer create();
};
struct Renderbuffer : Handle<detail::RenderbufferTraits> {
  using Handle::Handle;
  // Storage of the given internal format (GL_RGBA8, GL_DEPTH24_STENCIL8, ...), width x height.
  static Renderbuffer create(GLenum internalFormat, GLsizei width, GLsizei height);
};

class Texture : public Handle<detail::TextureTraits> {
 public:
  Texture() = default;
  explicit Texture(GLenum target);
  GLenum target() const { return target_; }
  // A texture buffer (samplerBuffer / usamplerBuffer) viewing `buffer` with `internalFormat`
  // (GL_RGBA32F, GL_R32UI, ...). The buffer must outlive the texture's use.
  static Texture bufferView(const Buffer& buffer, GLenum internalFormat);

 private:
  GLenum target_ = 0;
};

class Query : public Handle<detail::QueryTraits> {
 public:
  Query() = default;
  explicit Query(GLenum target);  // GL_TIME_ELAPSED, GL_TIMESTAMP, GL_PRIMITIVES_GENERATED, ...
  GLenum target() const { return target_; }
  // True once the result can be read without stalling (GL_QUERY_RESULT_AVAILABLE).
  bool available() const;
  GLuint64 result() const;  // call only when available(); never waits

 private:
  GLenum target_ = 0;
};

// Linked program; built by gl::buildProgram (shader.h).
struct Program : Handle<detail::ProgramTraits> {
  using Handle::Handle;
  // Uniform location looked up once at set-up; -1 when the linker removed or never had it.
  GLint uniform(const char* name) const { return glGetUniformLocation(id(), name); }
};

}  // namespace mfem::gl
