#pragma once
// Canvas: an RGB raster with the few primitives the report's plots need. Pixel (0, 0) is the top
// left; coordinates are in pixels (double, rounded); anything outside the image is clipped.
#include <array>
#include <filesystem>
#include <string>
#include <vector>

namespace mfem::bench::report {

using Rgb = std::array<unsigned char, 3>;

class Canvas {
 public:
  Canvas(int width, int height, Rgb background);  // width, height >= 1
  int width() const { return width_; }
  int height() const { return height_; }

  void set(int x, int y, Rgb colour);
  void fillRect(double x0, double y0, double x1, double y1, Rgb colour);
  // Line of `thickness` pixels; dashLength > 0 draws dashes of that many pixels with equal gaps,
  // the pattern starting `dashPhase` pixels in (pass the running length to dash a polyline).
  // Returns the line's length in pixels.
  double line(double x0, double y0, double x1, double y1, Rgb colour, double thickness = 1.0,
              double dashLength = 0.0, double dashPhase = 0.0);
  // Marker of radius r centred at (x, y): shape 0 square, 1 circle, 2 triangle, 3 diamond (mod 4).
  void marker(double x, double y, double r, int shape, Rgb colour);
  // Text in stb_easy_font strokes, `scale` pixels per font unit (a line is ~7 units high); (x, y) is
  // the top left. vertical = rotated 90 degrees counter-clockwise, (x, y) then the bottom left.
  void text(double x, double y, const std::string& s, double scale, Rgb colour, bool vertical = false);
  static double textWidth(const std::string& s, double scale);

  // Throws std::runtime_error naming the file when it cannot be written.
  void writePng(const std::filesystem::path& file) const;

 private:
  int width_, height_;
  std::vector<unsigned char> pixels_;  // width * height * 3, rows top to bottom
};

}  // namespace mfem::bench::report
