#include "render/offscreen.h"

#include <algorithm>
#include <stdexcept>
#include <string>

namespace mfem::render {

OffscreenTarget::OffscreenTarget(int width, int height, GLenum colourFormat) : width_(width), height_(height) {
  if (width < 1 || height < 1) throw std::runtime_error("OffscreenTarget: empty size");
  fbo_ = gl::Framebuffer::create();
  colour_ = gl::Renderbuffer::create(colourFormat, width, height);
  depth_ = gl::Renderbuffer::create(GL_DEPTH_COMPONENT24, width, height);
  glNamedFramebufferRenderbuffer(fbo_.id(), GL_COLOR_ATTACHMENT0, GL_RENDERBUFFER, colour_.id());
  glNamedFramebufferRenderbuffer(fbo_.id(), GL_DEPTH_ATTACHMENT, GL_RENDERBUFFER, depth_.id());
  const GLenum status = glCheckNamedFramebufferStatus(fbo_.id(), GL_FRAMEBUFFER);
  if (status != GL_FRAMEBUFFER_COMPLETE)
    throw std::runtime_error("OffscreenTarget: framebuffer incomplete, status " + std::to_string(status));
  fbo_.label("render.offscreen");
}

OffscreenTarget::~OffscreenTarget() {
  GLint draw = 0, read = 0;  // client-side state: no GPU round trip
  glGetIntegerv(GL_DRAW_FRAMEBUFFER_BINDING, &draw);
  glGetIntegerv(GL_READ_FRAMEBUFFER_BINDING, &read);
  if (GLuint(draw) == fbo_.id()) glBindFramebuffer(GL_DRAW_FRAMEBUFFER, GLuint(previousDraw_));
  if (GLuint(read) == fbo_.id()) glBindFramebuffer(GL_READ_FRAMEBUFFER, GLuint(previousRead_));
}

void OffscreenTarget::bind() const {
  GLint draw = 0, read = 0;
  glGetIntegerv(GL_DRAW_FRAMEBUFFER_BINDING, &draw);
  glGetIntegerv(GL_READ_FRAMEBUFFER_BINDING, &read);
  if (GLuint(draw) != fbo_.id()) previousDraw_ = draw;
  if (GLuint(read) != fbo_.id()) previousRead_ = read;
  glBindFramebuffer(GL_FRAMEBUFFER, fbo_.id());
  glViewport(0, 0, width_, height_);
}

void OffscreenTarget::readPixels(GLenum type, std::size_t bytes, void* out) const {
  glNamedFramebufferReadBuffer(fbo_.id(), GL_COLOR_ATTACHMENT0);
  GLint previous = 0;
  glGetIntegerv(GL_READ_FRAMEBUFFER_BINDING, &previous);
  glBindFramebuffer(GL_READ_FRAMEBUFFER, fbo_.id());
  glPixelStorei(GL_PACK_ALIGNMENT, 1);
  glReadnPixels(0, 0, width_, height_, GL_RGBA, type, GLsizei(bytes), out);
  glBindFramebuffer(GL_READ_FRAMEBUFFER, GLuint(previous));
}

std::vector<glm::vec4> OffscreenTarget::readFloat() const {
  std::vector<glm::vec4> pixels(std::size_t(width_) * std::size_t(height_));
  readPixels(GL_FLOAT, pixels.size() * sizeof(glm::vec4), pixels.data());
  return pixels;
}

std::vector<unsigned char> OffscreenTarget::readRgba8TopDown() const {
  const std::size_t row = std::size_t(width_) * 4;
  std::vector<unsigned char> bottomUp(row * std::size_t(height_)), topDown(bottomUp.size());
  readPixels(GL_UNSIGNED_BYTE, bottomUp.size(), bottomUp.data());
  for (int y = 0; y < height_; ++y)
    std::copy_n(bottomUp.begin() + std::ptrdiff_t(row * std::size_t(y)), row,
                topDown.begin() + std::ptrdiff_t(row * std::size_t(height_ - 1 - y)));
  return topDown;
}

}  // namespace mfem::render
