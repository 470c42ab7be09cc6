#include "app/export_state.h"

#include "app/vtu_writer.h"
#include "mesh/write_tet.h"

#include <stdexcept>

namespace mfem::app {

void exportState(const std::filesystem::path& file, const mesh::TetMesh& rest,
                 const std::vector<glm::dvec3>& position, const PointFields& fields) {
  if (position.size() != rest.position.size())
    throw std::runtime_error(file.string() + ": state has " + std::to_string(position.size()) +
                             " points, the mesh " + std::to_string(rest.position.size()));
  if (file.extension() == ".tet") {
    mesh::TetMesh deformed{position, rest.tets, rest.scalar, {}};
    mesh::writeTet(deformed, file);
  } else if (file.extension() == ".vtu") {
    try {
      checkPointFields(fields, position.size());
    } catch (const std::invalid_argument& e) {
      throw std::runtime_error(file.string() + ": " + e.what());
    }
    writeVtu(file, rest.tets, position, fields);
  } else {
    throw std::runtime_error(file.string() + ": export needs a .tet or .vtu file");
  }
}

}  // namespace mfem::app
