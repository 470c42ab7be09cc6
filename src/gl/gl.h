#pragma once
// The one include for OpenGL in this project: GLEW's loader (core profile 4.5 functions).
#include <GL/glew.h>

namespace mfem::gl {

// One of the context's integer limits (glGetIntegerv), e.g. GL_MAX_TEXTURE_BUFFER_SIZE.
inline GLint getInteger(GLenum name) {
  GLint value = 0;
  glGetIntegerv(name, &value);
  return value;
}

}  // namespace mfem::gl
