#pragma once
// Tet meshes for the sim tests: a box lattice of n.x * n.y * n.z points spanning `size` from the
// origin, 5 tets per cube (mesh::generateBeam, the same generator as `meshless-mesh beam`).
// beamMesh() is the seed's beam: 4 x 4 x 11 points, 0.3 x 0.3 x 1.0 m along +z, 176 points, 450 tets.
#include "mesh/generate_beam.h"

#include <glm/glm.hpp>

namespace mfem::test {

inline mesh::TetMesh latticeMesh(glm::ivec3 n, glm::dvec3 size) {
  return mesh::generateBeam(n.x, n.y, n.z, size.x, size.y, size.z);
}

inline mesh::TetMesh beamMesh() { return latticeMesh({4, 4, 11}, {0.3, 0.3, 1.0}); }

}  // namespace mfem::test
