#pragma once
// exportState: writes the final state to each file by extension: .tet (deformed positions, the
// rest mesh's tets and dataset scalar, mesh::writeTet) or .vtu (writeVtu with the solver's own
// fields, Simulation::readPointFields). `position` is #N world positions, m; `fields` the
// solver's, #N each. Throws std::runtime_error naming the file on failure.
#include "app/point_fields.h"
#include "mesh/tet_mesh.h"

#include <filesystem>
#include <vector>

namespace mfem::app {

void exportState(const std::filesystem::path& file, const mesh::TetMesh& rest,
                 const std::vector<glm::dvec3>& position, const PointFields& fields);

}  // namespace mfem::app
