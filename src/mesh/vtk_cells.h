#pragma once
// Shared by the VTK legacy and XML readers: keeps cells of type 10 (tetra) and 24 (quadratic tetra,
// first 4 ids = corners), counts every other cell as skipped.
#include "raw_mesh.h"

#include <cstdint>
#include <vector>

namespace mfem::mesh {

constexpr std::int64_t kVtkTetra = 10;
constexpr std::int64_t kVtkQuadraticTetra = 24;

// connectivity: all cells' point ids; begin: #cells+1 offsets into it, begin[0] = 0;
// types: #cells; lines: file line of each connectivity entry (may be empty -> fallbackLine).
// Throws MeshError on inconsistent arrays or a tet cell with the wrong number of ids.
void appendVtkTets(RawMesh& m, const std::vector<std::int64_t>& connectivity, const std::vector<std::int64_t>& begin,
                   const std::vector<std::int64_t>& types, const std::vector<std::size_t>& lines, std::size_t fallbackLine);

}  // namespace mfem::mesh
