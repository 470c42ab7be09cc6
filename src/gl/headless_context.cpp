#include "gl/headless_context.h"

#include <EGL/egl.h>
#include <EGL/eglext.h>

#include <cstdlib>
#include <cstring>
#include <stdexcept>
#include <vector>

namespace mfem::gl {
namespace {

template <class F>
F eglProc(const char* name) {
  return reinterpret_cast<F>(eglGetProcAddress(name));
}

// First EGL device that is not Mesa's software device, or EGL_NO_DISPLAY.
EGLDisplay deviceDisplay() {
  auto queryDevices = eglProc<PFNEGLQUERYDEVICESEXTPROC>("eglQueryDevicesEXT");
  auto queryString = eglProc<PFNEGLQUERYDEVICESTRINGEXTPROC>("eglQueryDeviceStringEXT");
  auto platformDisplay = eglProc<PFNEGLGETPLATFORMDISPLAYEXTPROC>("eglGetPlatformDisplayEXT");
  if (!queryDevices || !platformDisplay) return EGL_NO_DISPLAY;
  EGLint count = 0;
  if (!queryDevices(0, nullptr, &count) || count <= 0) return EGL_NO_DISPLAY;
  std::vector<EGLDeviceEXT> devices(static_cast<std::size_t>(count));
  queryDevices(count, devices.data(), &count);
  for (EGLDeviceEXT device : devices) {
    const char* ext = queryString ? queryString(device, EGL_EXTENSIONS) : nullptr;
    if (ext && std::strstr(ext, "EGL_MESA_device_software")) continue;
    EGLDisplay d = platformDisplay(EGL_PLATFORM_DEVICE_EXT, device, nullptr);
    EGLint major = 0, minor = 0;
    if (d != EGL_NO_DISPLAY && eglInitialize(d, &major, &minor)) return d;
  }
  return EGL_NO_DISPLAY;
}

EGLDisplay surfacelessDisplay() {
  auto platformDisplay = eglProc<PFNEGLGETPLATFORMDISPLAYEXTPROC>("eglGetPlatformDisplayEXT");
  if (!platformDisplay) return EGL_NO_DISPLAY;
  EGLDisplay d = platformDisplay(EGL_PLATFORM_SURFACELESS_MESA, EGL_DEFAULT_DISPLAY, nullptr);
  EGLint major = 0, minor = 0;
  return (d != EGL_NO_DISPLAY && eglInitialize(d, &major, &minor)) ? d : EGL_NO_DISPLAY;
}

EGLContext createContext(EGLDisplay display) {
  const EGLint configAttribs[] = {EGL_SURFACE_TYPE, EGL_PBUFFER_BIT, EGL_RENDERABLE_TYPE,
                                  EGL_OPENGL_BIT, EGL_NONE};
  EGLConfig config = nullptr;
  EGLint configs = 0;
  if (!eglChooseConfig(display, configAttribs, &config, 1, &configs) || configs == 0) config = nullptr;
  if (!eglBindAPI(EGL_OPENGL_API)) return EGL_NO_CONTEXT;
  const EGLint attribs[] = {EGL_CONTEXT_MAJOR_VERSION, 4, EGL_CONTEXT_MINOR_VERSION, 5,
                            EGL_CONTEXT_OPENGL_PROFILE_MASK, EGL_CONTEXT_OPENGL_CORE_PROFILE_BIT,
                            EGL_NONE};
  return eglCreateContext(display, config, EGL_NO_CONTEXT, attribs);
}

}  // namespace

HeadlessContext::HeadlessContext(int width, int height) : width_(width), height_(height) {
  const char* forced = std::getenv("MFEM_EGL_PLATFORM");
  const std::string want = forced ? forced : "";
  EGLDisplay display = EGL_NO_DISPLAY;
  if (want != "surfaceless") {
    display = deviceDisplay();
    platform_ = "device";
  }
  if (display == EGL_NO_DISPLAY && want != "device") {
    display = surfacelessDisplay();
    platform_ = "surfaceless";
  }
  if (display == EGL_NO_DISPLAY)
    throw std::runtime_error("EGL: no display on the device or surfaceless platform (is libegl-mesa0 installed?)");
  display_ = display;
  EGLContext context = createContext(display);
  if (context == EGL_NO_CONTEXT)
    throw std::runtime_error("EGL: cannot create an OpenGL 4.5 core context on the " + platform_ +
                             " platform (EGL error " + std::to_string(eglGetError()) + ")");
  context_ = context;
  eglMakeCurrent(display, EGL_NO_SURFACE, EGL_NO_SURFACE, context);
  glewExperimental = GL_TRUE;
  const GLenum glew = glewInit();
  // GLEW built for GLX reports GLEW_ERROR_NO_GLX_DISPLAY under EGL although every core function
  // loaded; accept it, but check that the functions we need really are there.
  if ((glew != GLEW_OK && glew != GLEW_ERROR_NO_GLX_DISPLAY) || !glCreateBuffers)
    throw std::runtime_error("GLEW could not load OpenGL 4.5 functions (error " + std::to_string(glew) + ")");
  GLint major = 0, minor = 0;
  glGetIntegerv(GL_MAJOR_VERSION, &major);
  glGetIntegerv(GL_MINOR_VERSION, &minor);
  if (major * 10 + minor < 45) {
    const char* version = reinterpret_cast<const char*>(glGetString(GL_VERSION));
    throw std::runtime_error(std::string("OpenGL 4.5 core needed, found ") + (version ? version : "?"));
  }
  color_ = Renderbuffer::create(GL_RGBA8, width, height);
  depth_ = Renderbuffer::create(GL_DEPTH24_STENCIL8, width, height);
  fbo_ = Framebuffer::create();
  glNamedFramebufferRenderbuffer(fbo_.id(), GL_COLOR_ATTACHMENT0, GL_RENDERBUFFER, color_.id());
  glNamedFramebufferRenderbuffer(fbo_.id(), GL_DEPTH_STENCIL_ATTACHMENT, GL_RENDERBUFFER, depth_.id());
  if (glCheckNamedFramebufferStatus(fbo_.id(), GL_FRAMEBUFFER) != GL_FRAMEBUFFER_COMPLETE)
    throw std::runtime_error("headless framebuffer incomplete");
  bindFramebuffer();
}

void HeadlessContext::bindFramebuffer() const {
  glBindFramebuffer(GL_FRAMEBUFFER, fbo_.id());
  glViewport(0, 0, width_, height_);
}

HeadlessContext::~HeadlessContext() {
  fbo_.reset();
  color_.reset();
  depth_.reset();
  auto display = static_cast<EGLDisplay>(display_);
  eglMakeCurrent(display, EGL_NO_SURFACE, EGL_NO_SURFACE, EGL_NO_CONTEXT);
  eglDestroyContext(display, static_cast<EGLContext>(context_));
  eglTerminate(display);
}

}  // namespace mfem::gl
