#include "bench/report_canvas.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

// The render library has its own non-static stb_image_write; ours is static to this file.
#define STB_IMAGE_WRITE_STATIC
#define STB_IMAGE_WRITE_IMPLEMENTATION
#include <stb/stb_image_write.h>
#include <stb/stb_easy_font.h>

namespace mfem::bench::report {

Canvas::Canvas(int width, int height, Rgb background)
    : width_(std::max(1, width)), height_(std::max(1, height)),
      pixels_(std::size_t(width_) * std::size_t(height_) * 3) {
  for (std::size_t i = 0; i < pixels_.size(); i += 3)
    std::copy(background.begin(), background.end(), pixels_.begin() + std::ptrdiff_t(i));
}

void Canvas::set(int x, int y, Rgb colour) {
  if (x < 0 || y < 0 || x >= width_ || y >= height_) return;
  std::copy(colour.begin(), colour.end(), pixels_.begin() + (std::ptrdiff_t(y) * width_ + x) * 3);
}

void Canvas::fillRect(double x0, double y0, double x1, double y1, Rgb colour) {
  const int xa = int(std::lround(std::min(x0, x1))), xb = int(std::lround(std::max(x0, x1)));
  const int ya = int(std::lround(std::min(y0, y1))), yb = int(std::lround(std::max(y0, y1)));
  for (int y = std::max(ya, 0); y <= std::min(yb, height_ - 1); ++y)
    for (int x = std::max(xa, 0); x <= std::min(xb, width_ - 1); ++x) set(x, y, colour);
}

double Canvas::line(double x0, double y0, double x1, double y1, Rgb colour, double thickness,
                    double dashLength, double dashPhase) {
  const double length = std::hypot(x1 - x0, y1 - y0);
  const int steps = std::max(1, int(std::ceil(length * 2.0)));
  const double half = 0.5 * (thickness - 1.0);
  for (int k = 0; k <= steps; ++k) {
    const double s = double(k) / steps;
    if (dashLength > 0.0 && std::fmod(dashPhase + s * length, 2.0 * dashLength) > dashLength) continue;
    const double x = x0 + s * (x1 - x0), y = y0 + s * (y1 - y0);
    fillRect(x - half, y - half, x + half, y + half, colour);
  }
  return length;
}

void Canvas::marker(double x, double y, double r, int shape, Rgb colour) {
  const int ir = int(std::ceil(r));
  for (int dy = -ir; dy <= ir; ++dy)
    for (int dx = -ir; dx <= ir; ++dx) {
      const double ax = std::abs(dx), ay = dy;
      bool inside = false;
      switch (shape % 4) {
        case 0: inside = true; break;
        case 1: inside = dx * dx + dy * dy <= r * r; break;
        case 2: inside = ay >= -r && ay <= r && ax <= 0.5 * (ay + r); break;
        default: inside = ax + std::abs(ay) <= r; break;
      }
      if (inside) set(int(std::lround(x)) + dx, int(std::lround(y)) + dy, colour);
    }
}

void Canvas::text(double x, double y, const std::string& s, double scale, Rgb colour, bool vertical) {
  std::vector<char> buffer(s.begin(), s.end());
  buffer.push_back('\0');
  // A quad is 4 vertices x 16 bytes (x, y, z, colour); a glyph takes up to ~12 quads.
  std::vector<float> quads(s.size() * 16 * 16 + 64);
  const int count = stb_easy_font_print(0.0f, 0.0f, buffer.data(), nullptr, quads.data(),
                                        int(quads.size() * sizeof(float)));
  for (int q = 0; q < count; ++q) {
    const float* v = quads.data() + q * 16;  // vertices 0 and 2 are opposite corners
    const double u0 = v[0] * scale, w0 = v[1] * scale, u1 = v[8] * scale, w1 = v[9] * scale;
    if (vertical)
      fillRect(x + w0, y - u0, x + w1 - 1.0, y - u1 + 1.0, colour);
    else
      fillRect(x + u0, y + w0, x + u1 - 1.0, y + w1 - 1.0, colour);
  }
}

double Canvas::textWidth(const std::string& s, double scale) {
  std::vector<char> buffer(s.begin(), s.end());
  buffer.push_back('\0');
  return stb_easy_font_width(buffer.data()) * scale;
}

void Canvas::writePng(const std::filesystem::path& file) const {
  if (!stbi_write_png(file.string().c_str(), width_, height_, 3, pixels_.data(), width_ * 3))
    throw std::runtime_error(file.string() + ": cannot write PNG");
}

}  // namespace mfem::bench::report
