#pragma once
// Writes a TetMesh as .tet (Quartet): "tet NV NT", NV lines "x y z" (plus " s" when the mesh has a
// scalar), NT lines "a b c d" (0-based). Plain Quartet-compatible unless there is a scalar.
// Doubles are written in their shortest exact form (std::to_chars), so a write/read round trip is exact.
// Throws MeshError("file:0: ...") when the file cannot be written.
#include "tet_mesh.h"

#include <filesystem>
#include <ostream>

namespace mfem::mesh {

void writeTet(const TetMesh& mesh, std::ostream& out);
void writeTet(const TetMesh& mesh, const std::filesystem::path& file);

}  // namespace mfem::mesh
