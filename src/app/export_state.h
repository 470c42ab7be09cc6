#pragma once
// exportState: writes the final state to each file by extension: .tet (deformed positions, the
// rest mesh's tets and dataset scalar, mesh::writeTet) or .vtu (writeVtu with computePointFields).
// `position` is #N world positions, m. Throws std::runtime_error naming the file on failure.
#include "mesh/tet_mesh.h"
#include "sim/settings.h"

#include <filesystem>
#include <vector>

namespace mfem::app {

void exportState(const std::filesystem::path& file, const mesh::TetMesh& rest,
                 const std::vector<glm::dvec3>& position, const sim::Settings& settings);

}  // namespace mfem::app
