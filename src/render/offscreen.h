#pragma once
// Offscreen target for screenshots and tests: an FBO with a colour renderbuffer (RGBA8 or
// RGBA32F) and a 24-bit depth renderbuffer. Reading it back stalls the pipeline: use it only for
// screenshots and tests, never in the frame loop.
#include "gl/handles.h"

#include <glm/glm.hpp>

#include <filesystem>
#include <vector>

namespace mfem::render {

class OffscreenTarget {
 public:
  // width, height >= 1; colourFormat GL_RGBA8 or GL_RGBA32F. Throws std::runtime_error when the
  // framebuffer is incomplete.
  OffscreenTarget(int width, int height, GLenum colourFormat = GL_RGBA8);
  // Rebinds the draw and read framebuffers that bind() replaced, if this target is still bound there:
  // deleting a bound framebuffer falls back to 0, which is incomplete in an EGL context without a
  // surface, and every later draw (transform feedback passes included) would fail silently.
  ~OffscreenTarget();
  OffscreenTarget(const OffscreenTarget&) = delete;
  OffscreenTarget& operator=(const OffscreenTarget&) = delete;
  int width() const { return width_; }
  int height() const { return height_; }
  void bind() const;  // binds as GL_FRAMEBUFFER and sets the viewport; remembers the previous bindings
  // READBACK: width x height RGBA, rows bottom to top (GL order), values in [0, 1].
  std::vector<glm::vec4> readFloat() const;
  // READBACK: 8-bit RGBA, rows top to bottom (image order), for PNG files.
  std::vector<unsigned char> readRgba8TopDown() const;

 private:
  int width_, height_;
  // READBACK: the colour attachment as width x height RGBA of `type` into out (bytes long), bottom
  // row first; the read binding is left as it was found.
  void readPixels(GLenum type, std::size_t bytes, void* out) const;

  mutable GLint previousDraw_ = 0, previousRead_ = 0;  // bindings bind() replaced
  gl::Framebuffer fbo_;
  gl::Renderbuffer colour_, depth_;
};

// Writes 8-bit RGBA rows top to bottom as PNG (stb_image_write). Throws std::runtime_error naming
// the file when rgba.size() != 4 * width * height or the file cannot be written.
void writePng(const std::filesystem::path& file, int width, int height, const std::vector<unsigned char>& rgba);

}  // namespace mfem::render
