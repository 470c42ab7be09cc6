#pragma once
// Summary numbers of a TetMesh (for `meshless-mesh info`, tests and scaling decisions).
#include "tet_mesh.h"

namespace mfem::mesh {

// det[b-a, c-a, d-a] of tet t: six times its signed volume (positive for a valid TetMesh).
double tetDeterminant(const TetMesh& mesh, const glm::uvec4& t);
// Sum of tet volumes, file units cubed.
double meshVolume(const TetMesh& mesh);
struct Box {
  glm::dvec3 min{0.0};
  glm::dvec3 max{0.0};
};
// Axis-aligned bounds of all positions (zero box when empty).
Box boundingBox(const std::vector<glm::dvec3>& position);
// Number of triangles used by exactly one tet (the boundary surface).
std::size_t boundaryFaceCount(const TetMesh& mesh);

}  // namespace mfem::mesh
