#pragma once
// The body's surface: the faces of a tet mesh that belong to exactly one tet.
#include "tet_mesh.h"

#include <glm/glm.hpp>

#include <cstdint>
#include <vector>

namespace mfem::mesh {

// Faces that belong to exactly one tet, as index triples into mesh.position, oriented so the
// normal (b-a)x(c-a) points out of the tet in the rest configuration. Topology only.
std::vector<glm::uvec3> boundaryFaces(const TetMesh& mesh);

// #vertices flags, 1 for a vertex of any of `faces` (indices < vertices), else 0.
std::vector<std::uint8_t> boundaryVertices(const std::vector<glm::uvec3>& faces, std::size_t vertices);

}  // namespace mfem::mesh
