#pragma once
// Runs the real meshless-fem binary (MFEM_APP_EXE) and reads its PNGs, for the CLI tests.
#include <cstdio>
#include <filesystem>
#include <string>
#include <sys/wait.h>
#include <vector>

namespace mfem::test {

struct RunResult {
  int status = -1;      // exit status
  std::string output;   // stdout and stderr together
};

inline RunResult runApp(const std::string& args, const std::string& prefix = "") {
  const std::string command = prefix + "'" MFEM_APP_EXE "' " + args + " 2>&1";
  RunResult r;
  FILE* pipe = popen(command.c_str(), "r");
  if (!pipe) return r;
  char buffer[4096];
  while (std::fgets(buffer, sizeof buffer, pipe)) r.output += buffer;
  const int raw = pclose(pipe);
  r.status = WIFEXITED(raw) ? WEXITSTATUS(raw) : -1;
  return r;
}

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
