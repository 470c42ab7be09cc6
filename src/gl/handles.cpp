#include "gl/handles.h"

namespace mfem::gl {

Buffer::Buffer(GLsizeiptr bytes, const void* data, GLbitfield flags) : size_(bytes) {
  GLuint name = 0;
  glCreateBuffers(1, &name);
  // Zero-sized storage is an error in GL; keep one byte so empty arrays still get a valid name.
  glNamedBufferStorage(name, bytes > 0 ? bytes : 1, bytes > 0 ? data : nullptr, flags);
  static_cast<Handle&>(*this) = Handle(name);
}

VertexArray VertexArray::create() {
  GLuint n = 0;
  glCreateVertexArrays(1, &n);
  return VertexArray(n);
}

TransformFeedback TransformFeedback::create() {
  GLuint n = 0;
  glCreateTransformFeedbacks(1, &n);
  return TransformFeedback(n);
}

Framebuffer Framebuffer::create() {
  GLuint n = 0;
  glCreateFramebuffers(1, &n);
  return Framebuffer(n);
}

Renderbuffer Renderbuffer::create(GLenum internalFormat, GLsizei width, GLsizei height) {
  GLuint n = 0;
  glCreateRenderbuffers(1, &n);
  glNamedRenderbufferStorage(n, internalFormat, width, height);
  return Renderbuffer(n);
}

Texture::Texture(GLenum target) : target_(target) {
  GLuint n = 0;
  glCreateTextures(target, 1, &n);
  static_cast<Handle&>(*this) = Handle(n);
}

Texture Texture::bufferView(const Buffer& buffer, GLenum internalFormat) {
  Texture t(GL_TEXTURE_BUFFER);
  glTextureBuffer(t.id(), internalFormat, buffer.id());
  return t;
}

Query::Query(GLenum target) : target_(target) {
  GLuint n = 0;
  glCreateQueries(target, 1, &n);
  static_cast<Handle&>(*this) = Handle(n);
}

bool Query::available() const {
  GLuint ready = GL_FALSE;
  glGetQueryObjectuiv(id(), GL_QUERY_RESULT_AVAILABLE, &ready);
  return ready == GL_TRUE;
}

GLuint64 Query::result() const {
  GLuint64 value = 0;
  glGetQueryObjectui64v(id(), GL_QUERY_RESULT_NO_WAIT, &value);
  return value;
}

}  // namespace mfem::gl
