#include "boundary.h"

#include <algorithm>
#include <array>
#include <map>

namespace mfem::mesh {
namespace {

// Faces of tet (a, b, c, d) with det > 0, each listed so its normal points outwards.
std::array<glm::uvec3, 4> outwardFaces(const glm::uvec4& t) {
  return {glm::uvec3(t.x, t.z, t.y), glm::uvec3(t.x, t.y, t.w), glm::uvec3(t.x, t.w, t.z),
          glm::uvec3(t.y, t.z, t.w)};
}

}  // namespace

std::vector<glm::uvec3> boundaryFaces(const TetMesh& mesh) {
  std::map<std::array<unsigned, 3>, std::pair<int, glm::uvec3>> seen;
  for (const glm::uvec4& t : mesh.tets)
    for (const glm::uvec3& f : outwardFaces(t)) {
      std::array<unsigned, 3> key{f.x, f.y, f.z};
      std::sort(key.begin(), key.end());
      auto& entry = seen[key];
      entry.first += 1;
      entry.second = f;
    }
  std::vector<glm::uvec3> faces;
  for (const auto& [key, entry] : seen)
    if (entry.first == 1) faces.push_back(entry.second);
  return faces;
}

std::vector<std::uint8_t> boundaryVertices(const std::vector<glm::uvec3>& faces, std::size_t vertices) {
  std::vector<std::uint8_t> on(vertices, 0);
  for (const glm::uvec3& f : faces) on[f.x] = on[f.y] = on[f.z] = 1;
  return on;
}

}  // namespace mfem::mesh
