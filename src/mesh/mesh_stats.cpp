#include "boundary.h"
#include "mesh_stats.h"

#include <algorithm>
#include <array>
#include <map>

namespace mfem::mesh {

double tetDeterminant(const TetMesh& mesh, const glm::uvec4& t) {
  const glm::dvec3 a = mesh.position[t[0]];
  return glm::determinant(glm::dmat3(mesh.position[t[1]] - a, mesh.position[t[2]] - a, mesh.position[t[3]] - a));
}

std::size_t invertedTets(const std::vector<glm::uvec4>& tets, const std::vector<glm::dvec3>& x) {
  std::size_t n = 0;
  for (const glm::uvec4& t : tets) {
    const glm::dvec3 a = x[t[0]];
    if (glm::determinant(glm::dmat3(x[t[1]] - a, x[t[2]] - a, x[t[3]] - a)) < 0.0) ++n;
  }
  return n;
}

double meshVolume(const TetMesh& mesh) {
  double sum = 0.0;
  for (const auto& t : mesh.tets) sum += tetDeterminant(mesh, t) / 6.0;
  return sum;
}

Box boundingBox(const std::vector<glm::dvec3>& position) {
  Box b;
  if (position.empty()) return b;
  b.min = b.max = position.front();
  for (const auto& p : position) {
    b.min = glm::min(b.min, p);
    b.max = glm::max(b.max, p);
  }
  return b;
}

std::size_t boundaryFaceCount(const TetMesh& mesh) { return boundaryFaces(mesh).size(); }

}  // namespace mfem::mesh
