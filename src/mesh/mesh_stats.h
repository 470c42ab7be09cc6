#pragma once
// Summary numbers of a TetMesh (for `meshless-mesh info`, tests and scaling decisions).
#include "tet_mesh.h"

namespace mfem::mesh {

// det[b-a, c-a, d-a] of tet t: six times its signed volume (positive for a valid TetMesh).
double tetDeterminant(const TetMesh& mesh, const glm::uvec4& t);
// The folded-mesh meter: tets whose deformed volume det[x_b-x_a, x_c-x_a, x_d-x_a] / 6 is negative,
// for positions x (#V) of the tets' vertices. The GPU's twin is sim/gpu/watchdog.h's inverted count.
std::size_t invertedTets(const std::vector<glm::uvec4>& tets, const std::vector<glm::dvec3>& x);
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
