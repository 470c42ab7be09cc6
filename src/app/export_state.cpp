#include "app/export_state.h"

#include "app/point_fields.h"
#include "app/vtu_writer.h"
#include "mesh/write_tet.h"
#include "sim/cpu/precompute.h"

#include <stdexcept>

namespace mfem::app {

void exportState(const std::filesystem::path& file, const mesh::TetMesh& rest,
                 const std::vector<glm::dvec3>& position, const sim::Settings& settings) {
  if (position.size() != rest.position.size())
    throw std::runtime_error(file.string() + ": state has " + std::to_string(position.size()) +
                             " points, the mesh " + std::to_string(rest.position.size()));
  if (file.extension() == ".tet") {
    mesh::TetMesh deformed{position, rest.tets, rest.scalar, {}};
    mesh::writeTet(deformed, file);
  } else if (file.extension() == ".vtu") {
    // The rest data of the solver's own precompute, so the fields match what it simulated.
    const sim::cpu::PointData data =
        sim::cpu::initPointData(rest, settings.kernel, settings.support, settings.material.density);
    writeVtu(file, rest.tets, position, computePointFields(data, position, settings.material));
  } else {
    throw std::runtime_error(file.string() + ": export needs a .tet or .vtu file");
  }
}

}  // namespace mfem::app
