#pragma once
// Runs the real meshless-fem binary (run_app.h) and reads its PNGs, for the CLI tests.
#include "run_app.h"

#include <cstdlib>
#include <filesystem>
#include <string>
#include <vector>

namespace mfem::test {

inline bool onPath(const std::string& tool) {
  return std::system(("command -v " + tool + " > /dev/null 2>&1").c_str()) == 0;
}

inline std::filesystem::path scratch(const std::string& name) {
  return std::filesystem::temp_directory_path() / ("mfem_app_" + name);
}

struct Image {
  int width = 0, height = 0;
  std::vector<unsigned char> rgb;  // 3 bytes per pixel
};
Image readPng(const std::filesystem::path& file);  // empty image when unreadable

// Standard deviation of the grey level over the image, 0..255.
double greyDeviation(const Image& image);
// Mean absolute difference of the two images' bytes (same size), 0..255.
double meanDifference(const Image& a, const Image& b);

}  // namespace mfem::test
