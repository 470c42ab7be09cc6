#pragma once
// ImGuiLayer: the Dear ImGui context and its GLFW + OpenGL 3 backends for one window (RAII).
// ImGui installs its GLFW callbacks after the Window's and chains to them. It draws last in a
// frame, into the window's framebuffer; the sim's and renderer's GL objects are never its business.
struct GLFWwindow;

namespace mfem::app {

class ImGuiLayer {
 public:
  explicit ImGuiLayer(GLFWwindow* window);
  ~ImGuiLayer();
  ImGuiLayer(const ImGuiLayer&) = delete;
  ImGuiLayer& operator=(const ImGuiLayer&) = delete;
  void newFrame() const;
  void render() const;  // binds the default framebuffer and draws the widgets
};

}  // namespace mfem::app
