#include "app/open_input.h"

#include "mesh/load_mesh.h"

namespace mfem::app {

Input openInput(const std::filesystem::path& file, const std::vector<std::string>& overrides) {
  if (!std::filesystem::exists(file)) throw std::runtime_error(file.string() + ": no such file");
  Input in;
  in.source = file;
  in.isScene = file.extension() == ".json";
  if (in.isScene) {
    in.scene = sim::loadScene(file);
    if (!std::filesystem::exists(in.scene.mesh))
      throw std::runtime_error(file.string() + ": mesh '" + in.scene.mesh.string() +
                               "' not found (third-party datasets live in shared/data beside the clone)");
  } else {
    in.scene.mesh = file;
  }
  for (const std::string& assignment : overrides) sim::applyOverride(in.scene, assignment);
  in.mesh = mesh::loadMesh(in.scene.mesh);
  return in;
}

}  // namespace mfem::app
