#pragma once
// An OpenGL 4.5 core context with no display, through EGL: the device platform when a GPU is
// present (EGL_EXT_device_enumeration, first non-software device), else Mesa's surfaceless
// platform (llvmpipe). Since there is no default framebuffer, it owns an RGBA8 + depth FBO of the
// requested size and keeps it bound: every draw, transform feedback included, needs a complete FBO.
// MFEM_EGL_PLATFORM=surfaceless|device forces one platform.
// Throws std::runtime_error naming what was found when no 4.5 core context can be made.
#include "gl/handles.h"

#include <string>

namespace mfem::gl {

class HeadlessContext {
 public:
  HeadlessContext(int width = 64, int height = 64);
  ~HeadlessContext();
  HeadlessContext(const HeadlessContext&) = delete;
  HeadlessContext& operator=(const HeadlessContext&) = delete;

  int width() const { return width_; }
  int height() const { return height_; }
  GLuint framebuffer() const { return fbo_.id(); }
  // Binds the context's FBO again (after a pass bound its own) and sets the viewport.
  void bindFramebuffer() const;
  const std::string& platform() const { return platform_; }  // "device" or "surfaceless"

 private:
  void* display_ = nullptr;  // EGLDisplay
  void* context_ = nullptr;  // EGLContext
  int width_, height_;
  std::string platform_;
  Framebuffer fbo_;
  Renderbuffer color_, depth_;
};

}  // namespace mfem::gl
