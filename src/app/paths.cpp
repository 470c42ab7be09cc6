#include "app/paths.h"

#include <algorithm>
#include <cstdlib>
#include <optional>

namespace mfem::app {
namespace {
std::optional<std::filesystem::path>& overrideDir() {
  static std::optional<std::filesystem::path> dir;
  return dir;
}
}  // namespace

std::filesystem::path dataDir() {
  if (overrideDir()) return *overrideDir();
  if (const char* env = std::getenv("MFEM_DATA_DIR"); env && *env) return env;
  return MFEM_DATA_DIR;
}

void setDataDir(const std::filesystem::path& dir) { overrideDir() = dir; }

std::filesystem::path defaultScene() { return dataDir() / "scenes" / "liver.json"; }

std::vector<std::filesystem::path> listScenes() {
  std::vector<std::filesystem::path> scenes;
  std::error_code ec;
  for (const auto& entry : std::filesystem::directory_iterator(dataDir() / "scenes", ec))
    if (entry.path().extension() == ".json") scenes.push_back(entry.path());
  std::sort(scenes.begin(), scenes.end());
  return scenes;
}

}  // namespace mfem::app
