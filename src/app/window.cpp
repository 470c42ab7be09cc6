#include "app/window.h"

#include "gl/gl.h"

#include <GLFW/glfw3.h>
#include <imgui.h>

#include <algorithm>
#include <stdexcept>
#include <utility>

namespace mfem::app {
namespace {

Window& self(GLFWwindow* w) { return *static_cast<Window*>(glfwGetWindowUserPointer(w)); }
bool imguiWantsMouse() { return ImGui::GetCurrentContext() && ImGui::GetIO().WantCaptureMouse; }
bool imguiWantsKeys() { return ImGui::GetCurrentContext() && ImGui::GetIO().WantCaptureKeyboard; }

std::string lastGlfwError() {
  const char* text = nullptr;
  glfwGetError(&text);
  return text ? text : "unknown error";
}

// What an unversioned context offers, for the "no GL 4.5" message.
std::string probeVersion() {
  glfwDefaultWindowHints();
  glfwWindowHint(GLFW_VISIBLE, GLFW_FALSE);
  GLFWwindow* probe = glfwCreateWindow(16, 16, "probe", nullptr, nullptr);
  if (!probe) return "no OpenGL context at all (" + lastGlfwError() + ")";
  glfwMakeContextCurrent(probe);
  using GetString = const unsigned char* (*)(unsigned);
  auto getString = reinterpret_cast<GetString>(glfwGetProcAddress("glGetString"));
  const unsigned char* version = getString ? getString(GL_VERSION) : nullptr;
  const unsigned char* renderer = getString ? getString(GL_RENDERER) : nullptr;
  std::string found = std::string("OpenGL ") + (version ? (const char*)version : "?") + " on " +
                      (renderer ? (const char*)renderer : "?");
  glfwDestroyWindow(probe);
  return found;
}

glm::vec2 toFramebuffer(GLFWwindow* w, double x, double y) {
  int ww = 1, wh = 1, fw = 1, fh = 1;
  glfwGetWindowSize(w, &ww, &wh);
  glfwGetFramebufferSize(w, &fw, &fh);
  return {float(x) * float(fw) / float(std::max(ww, 1)), float(y) * float(fh) / float(std::max(wh, 1))};
}

Key toKey(int key) {
  switch (key) {
    case GLFW_KEY_SPACE: return Key::Space;
    case GLFW_KEY_S: return Key::S;
    case GLFW_KEY_R: return Key::R;
    case GLFW_KEY_F: return Key::F;
    case GLFW_KEY_O: return Key::O;
    case GLFW_KEY_D: return Key::D;
    case GLFW_KEY_P: return Key::P;
    case GLFW_KEY_F12: return Key::F12;
    case GLFW_KEY_ESCAPE: return Key::Escape;
    default: return Key::Other;
  }
}

}  // namespace

Window::Window(glm::ivec2 size, const std::string& title, bool vsync, InputController& input) : input_(input) {
  if (!glfwInit()) throw std::runtime_error("GLFW: cannot initialise (" + lastGlfwError() + "); no display?");
  glfwWindowHint(GLFW_CONTEXT_VERSION_MAJOR, 4);
  glfwWindowHint(GLFW_CONTEXT_VERSION_MINOR, 5);
  glfwWindowHint(GLFW_OPENGL_PROFILE, GLFW_OPENGL_CORE_PROFILE);
  glfwWindowHint(GLFW_OPENGL_FORWARD_COMPAT, GLFW_TRUE);
  window_ = glfwCreateWindow(size.x, size.y, title.c_str(), nullptr, nullptr);
  if (!window_) {
    const std::string why = lastGlfwError(), found = probeVersion();
    glfwTerminate();
    throw std::runtime_error("no OpenGL 4.5 core context (" + why + "); found " + found);
  }
  glfwMakeContextCurrent(window_);
  glewExperimental = GL_TRUE;
  if (const GLenum err = glewInit(); err != GLEW_OK) {
    glfwDestroyWindow(window_);
    glfwTerminate();
    throw std::runtime_error(std::string("GLEW: ") + reinterpret_cast<const char*>(glewGetErrorString(err)));
  }
  setVsync(vsync);
  glfwSetWindowUserPointer(window_, this);
  glfwSetMouseButtonCallback(window_, onMouseButton);
  glfwSetCursorPosCallback(window_, onCursor);
  glfwSetScrollCallback(window_, onScroll);
  glfwSetKeyCallback(window_, onKey);
  glfwSetDropCallback(window_, onDrop);
}

Window::~Window() {
  glfwDestroyWindow(window_);
  glfwTerminate();
}

bool Window::shouldClose() const { return glfwWindowShouldClose(window_); }
void Window::requestClose() { glfwSetWindowShouldClose(window_, GLFW_TRUE); }
void Window::poll() const { glfwPollEvents(); }
void Window::waitEvents() const { glfwWaitEventsTimeout(0.1); }
bool Window::iconified() const { return glfwGetWindowAttrib(window_, GLFW_ICONIFIED) != 0; }
void Window::setVsync(bool on) { glfwSwapInterval(on ? 1 : 0); }
void Window::swap() const { glfwSwapBuffers(window_); }
void Window::setTitle(const std::string& title) const { glfwSetWindowTitle(window_, title.c_str()); }

glm::ivec2 Window::framebufferSize() const {
  glm::ivec2 s;
  glfwGetFramebufferSize(window_, &s.x, &s.y);
  return s;
}

std::optional<std::filesystem::path> Window::takeDroppedFile() { return std::exchange(dropped_, std::nullopt); }

void Window::onMouseButton(GLFWwindow* w, int button, int action, int mods) {
  const MouseButton b = button == GLFW_MOUSE_BUTTON_MIDDLE ? MouseButton::Middle
                        : button == GLFW_MOUSE_BUTTON_RIGHT ? MouseButton::Right
                                                            : MouseButton::Left;
  const Modifiers m{(mods & GLFW_MOD_SHIFT) != 0, (mods & GLFW_MOD_CONTROL) != 0};
  self(w).input_.mouseButton(b, action == GLFW_PRESS, m, imguiWantsMouse());
}

void Window::onCursor(GLFWwindow* w, double x, double y) { self(w).input_.cursor(toFramebuffer(w, x, y)); }
void Window::onScroll(GLFWwindow* w, double, double dy) { self(w).input_.scroll(float(dy), imguiWantsMouse()); }

void Window::onKey(GLFWwindow* w, int key, int, int action, int) {
  if (action == GLFW_PRESS) self(w).input_.key(toKey(key), imguiWantsKeys());
}

void Window::onDrop(GLFWwindow* w, int count, const char** paths) {
  if (count > 0) self(w).dropped_ = paths[0];
}

}  // namespace mfem::app
