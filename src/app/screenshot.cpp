#include "app/screenshot.h"

#include <algorithm>
#include <vector>

namespace mfem::app {

void saveWindowScreenshot(const std::filesystem::path& file, glm::ivec2 size) {
  const std::size_t row = 4 * std::size_t(size.x);
  std::vector<unsigned char> bottomUp(row * std::size_t(size.y)), topDown(bottomUp.size());
  glBindFramebuffer(GL_READ_FRAMEBUFFER, 0);
  glReadBuffer(GL_BACK);
  glPixelStorei(GL_PACK_ALIGNMENT, 1);
  glReadPixels(0, 0, size.x, size.y, GL_RGBA, GL_UNSIGNED_BYTE, bottomUp.data());
  for (int y = 0; y < size.y; ++y)
    std::copy_n(bottomUp.begin() + std::ptrdiff_t(row * std::size_t(size.y - 1 - y)), row,
                topDown.begin() + std::ptrdiff_t(row * std::size_t(y)));
  for (std::size_t i = 3; i < topDown.size(); i += 4) topDown[i] = 255;  // the window is opaque
  render::writePng(file, size.x, size.y, topDown);
}

void saveOffscreenScreenshot(const std::filesystem::path& file, const render::OffscreenTarget& target) {
  render::writePng(file, target.width(), target.height(), target.readRgba8TopDown());
}

}  // namespace mfem::app
