#pragma once
// writeVtu: a deformed tet mesh as VTK XML UnstructuredGrid (.vtu), ASCII arrays, readable by
// ParaView and by mesh::loadMesh. Points are the deformed positions; PointData holds
// "displacement" (3 comp., m), "strain_energy_density" (J/m^3), "von_mises" (Pa), "det_F".
// Throws std::runtime_error("file: cannot write") on an I/O failure, std::invalid_argument when
// an array's length differs from #position.
#include "app/point_fields.h"
#include "mesh/tet_mesh.h"

#include <filesystem>
#include <ostream>

namespace mfem::app {

void writeVtu(std::ostream& out, const std::vector<glm::uvec4>& tets, const std::vector<glm::dvec3>& position,
              const PointFields& fields);
void writeVtu(const std::filesystem::path& file, const std::vector<glm::uvec4>& tets,
              const std::vector<glm::dvec3>& position, const PointFields& fields);

}  // namespace mfem::app
