// The one translation unit with stb_image_write's implementation.
#include "render/offscreen.h"

#define STB_IMAGE_WRITE_IMPLEMENTATION
#include <stb/stb_image_write.h>

#include <stdexcept>

namespace mfem::render {

void writePng(const std::filesystem::path& file, int width, int height, const std::vector<unsigned char>& rgba) {
  if (width < 1 || height < 1 || rgba.size() != std::size_t(width) * std::size_t(height) * 4)
    throw std::runtime_error(file.string() + ": writePng: pixel count does not match the size");
  if (!stbi_write_png(file.string().c_str(), width, height, 4, rgba.data(), width * 4))
    throw std::runtime_error(file.string() + ": cannot write PNG");
}

}  // namespace mfem::render
