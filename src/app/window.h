#pragma once
// Window: a GLFW window with an OpenGL 4.5 core context (GLEW loaded), whose callbacks feed an
// InputController (cursor in framebuffer pixels, top-left origin) unless ImGui wants the event.
// Files dropped onto the window are queued for takeDroppedFile(). Owns glfwInit/glfwTerminate.
// Throws std::runtime_error: no display ("GLFW: ..."), or no 4.5 core context, naming the
// OpenGL version that was found instead.
#include "app/input.h"

#include <filesystem>
#include <optional>
#include <string>

struct GLFWwindow;

namespace mfem::app {

class Window {
 public:
  Window(glm::ivec2 size, const std::string& title, bool vsync, InputController& input);
  ~Window();
  Window(const Window&) = delete;
  Window& operator=(const Window&) = delete;

  GLFWwindow* handle() const { return window_; }
  bool shouldClose() const;
  void requestClose();
  void poll() const;          // glfwPollEvents
  void waitEvents() const;    // glfwWaitEvents (while iconified)
  bool iconified() const;
  glm::ivec2 framebufferSize() const;
  void setVsync(bool on);
  void swap() const;
  void setTitle(const std::string& title) const;
  std::optional<std::filesystem::path> takeDroppedFile();

 private:
  static void onMouseButton(GLFWwindow* w, int button, int action, int mods);
  static void onCursor(GLFWwindow* w, double x, double y);
  static void onScroll(GLFWwindow* w, double dx, double dy);
  static void onKey(GLFWwindow* w, int key, int scancode, int action, int mods);
  static void onDrop(GLFWwindow* w, int count, const char** paths);

  GLFWwindow* window_ = nullptr;
  InputController& input_;
  std::optional<std::filesystem::path> dropped_;
};

}  // namespace mfem::app
