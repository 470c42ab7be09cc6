#pragma once
// Counts the GL calls that read GPU memory back or wait for the GPU, while armed:
// glGetBufferSubData, glGetNamedBufferSubData, glMapBuffer(Range), glMapNamedBuffer(Range) (GLEW's
// function pointers, swapped for counting wrappers) and glReadPixels, glFinish (core 1.x entry
// points that GLEW does not wrap: defined here, so this executable's definition takes precedence
// over libGL's, and forwarded with dlsym(RTLD_NEXT)). Include in exactly one test file.
// It also records uploads by glNamedBufferSubData, by the label of the buffer they write
// (glObjectLabel; "" for an unlabelled one), so a test can check what a frame re-uploads.
#include "gl/gl.h"

#include <dlfcn.h>

#include <map>
#include <string>

namespace mfem::test {

struct ReadbackCounter {
  static ReadbackCounter& get() {
    static ReadbackCounter c;
    return c;
  }
  bool armed = false;
  std::map<std::string, int> calls;
  std::map<std::string, int> uploads;  // buffer label -> glNamedBufferSubData calls
  int total() const {
    int n = 0;
    for (const auto& [name, count] : calls) n += count;
    return n;
  }
  void hit(const char* name) {
    if (armed) ++calls[name];
  }
};

namespace readback_detail {
inline PFNGLGETBUFFERSUBDATAPROC realGetBufferSubData;
inline PFNGLGETNAMEDBUFFERSUBDATAPROC realGetNamedBufferSubData;
inline PFNGLMAPBUFFERPROC realMapBuffer;
inline PFNGLMAPBUFFERRANGEPROC realMapBufferRange;
inline PFNGLMAPNAMEDBUFFERPROC realMapNamedBuffer;
inline PFNGLMAPNAMEDBUFFERRANGEPROC realMapNamedBufferRange;
inline PFNGLNAMEDBUFFERSUBDATAPROC realNamedBufferSubData;

inline void GLAPIENTRY namedBufferSubData(GLuint b, GLintptr o, GLsizeiptr s, const void* d) {
  if (ReadbackCounter::get().armed) {
    char label[256] = {};
    GLsizei length = 0;
    glGetObjectLabel(GL_BUFFER, b, sizeof(label), &length, label);
    ++ReadbackCounter::get().uploads[std::string(label, std::size_t(length))];
  }
  realNamedBufferSubData(b, o, s, d);
}

inline void GLAPIENTRY getBufferSubData(GLenum t, GLintptr o, GLsizeiptr s, void* d) {
  ReadbackCounter::get().hit("glGetBufferSubData");
  realGetBufferSubData(t, o, s, d);
}
inline void GLAPIENTRY getNamedBufferSubData(GLuint b, GLintptr o, GLsizeiptr s, void* d) {
  ReadbackCounter::get().hit("glGetNamedBufferSubData");
  realGetNamedBufferSubData(b, o, s, d);
}
inline void* GLAPIENTRY mapBuffer(GLenum t, GLenum a) {
  ReadbackCounter::get().hit("glMapBuffer");
  return realMapBuffer(t, a);
}
inline void* GLAPIENTRY mapBufferRange(GLenum t, GLintptr o, GLsizeiptr l, GLbitfield a) {
  ReadbackCounter::get().hit("glMapBufferRange");
  return realMapBufferRange(t, o, l, a);
}
inline void* GLAPIENTRY mapNamedBuffer(GLuint b, GLenum a) {
  ReadbackCounter::get().hit("glMapNamedBuffer");
  return realMapNamedBuffer(b, a);
}
inline void* GLAPIENTRY mapNamedBufferRange(GLuint b, GLintptr o, GLsizeiptr l, GLbitfield a) {
  ReadbackCounter::get().hit("glMapNamedBufferRange");
  return realMapNamedBufferRange(b, o, l, a);
}
}  // namespace readback_detail

// Swaps GLEW's pointers for the counting wrappers (after the context exists) and back.
class ReadbackWatch {
 public:
  ReadbackWatch() {
    using namespace readback_detail;
    realGetBufferSubData = std::exchange(__glewGetBufferSubData, getBufferSubData);
    realGetNamedBufferSubData = std::exchange(__glewGetNamedBufferSubData, getNamedBufferSubData);
    realMapBuffer = std::exchange(__glewMapBuffer, mapBuffer);
    realMapBufferRange = std::exchange(__glewMapBufferRange, mapBufferRange);
    realMapNamedBuffer = std::exchange(__glewMapNamedBuffer, mapNamedBuffer);
    realMapNamedBufferRange = std::exchange(__glewMapNamedBufferRange, mapNamedBufferRange);
    realNamedBufferSubData = std::exchange(__glewNamedBufferSubData, namedBufferSubData);
    ReadbackCounter::get().calls.clear();
    ReadbackCounter::get().uploads.clear();
    ReadbackCounter::get().armed = true;
  }
  ~ReadbackWatch() {
    using namespace readback_detail;
    ReadbackCounter::get().armed = false;
    __glewGetBufferSubData = realGetBufferSubData;
    __glewGetNamedBufferSubData = realGetNamedBufferSubData;
    __glewMapBuffer = realMapBuffer;
    __glewMapBufferRange = realMapBufferRange;
    __glewMapNamedBuffer = realMapNamedBuffer;
    __glewMapNamedBufferRange = realMapNamedBufferRange;
    __glewNamedBufferSubData = realNamedBufferSubData;
  }
  ReadbackWatch(const ReadbackWatch&) = delete;
  ReadbackWatch& operator=(const ReadbackWatch&) = delete;
};

}  // namespace mfem::test

extern "C" {
void GLAPIENTRY glReadPixels(GLint x, GLint y, GLsizei w, GLsizei h, GLenum f, GLenum t, void* p) {
  using Fn = void(GLAPIENTRY*)(GLint, GLint, GLsizei, GLsizei, GLenum, GLenum, void*);
  static const Fn real = reinterpret_cast<Fn>(dlsym(RTLD_NEXT, "glReadPixels"));
  mfem::test::ReadbackCounter::get().hit("glReadPixels");
  real(x, y, w, h, f, t, p);
}
void GLAPIENTRY glFinish() {
  using Fn = void(GLAPIENTRY*)();
  static const Fn real = reinterpret_cast<Fn>(dlsym(RTLD_NEXT, "glFinish"));
  mfem::test::ReadbackCounter::get().hit("glFinish");
  real();
}
}
