#pragma once
// Where the program finds data/ (scenes, bundled meshes): a --data-dir flag, else $MFEM_DATA_DIR,
// else the compile-time MFEM_DATA_DIR (the source tree), so the binary works from any directory.
// The shader folder works the same way through gl::shaderDir() / gl::setShaderDir().
#include <filesystem>
#include <vector>

namespace mfem::app {

std::filesystem::path dataDir();
void setDataDir(const std::filesystem::path& dir);  // command-line override; wins over the env var

// data/scenes/liver.json: what `meshless-fem` opens with no file argument.
std::filesystem::path defaultScene();
// Every *.json in data/scenes, sorted by name (empty when the folder is missing).
std::vector<std::filesystem::path> listScenes();

}  // namespace mfem::app
