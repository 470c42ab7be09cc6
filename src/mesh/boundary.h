#pragma once
// The body's surface: the faces of a tet mesh that belong to exactly one tet.
#include "tet_mesh.h"

#include <glm/glm.hpp>

#include <vector>

namespace mfem::mesh {

// Faces that belong to exactly one tet, as index triples into mesh.position, oriented so the
// normal (b-a)x(c-a) points out of the tet in the rest configuration. Topology only.
std::vector<glm::uvec3> boundaryFaces(const TetMesh& mesh);

}  // namespace mfem::mesh
