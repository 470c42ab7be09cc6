#pragma once
// Hand-built tet meshes for the sim tests: a box lattice of n.x * n.y * n.z points spanning `size`
// from the origin, each cube split into 5 tets (mirrored in alternate cubes so faces conform).
// beamMesh() is the seed's beam: 4 x 4 x 11 points, 0.3 x 0.3 x 1.0 m along +z, 176 points, 450 tets.
#include "mesh/tet_mesh.h"

#include <glm/glm.hpp>

#include <array>
#include <utility>

namespace mfem::test {

inline mesh::TetMesh latticeMesh(glm::ivec3 n, glm::dvec3 size) {
  mesh::TetMesh m;
  auto id = [&](int i, int j, int k) { return unsigned((k * n.y + j) * n.x + i); };
  for (int k = 0; k < n.z; ++k)
    for (int j = 0; j < n.y; ++j)
      for (int i = 0; i < n.x; ++i)
        m.position.push_back(glm::dvec3(i, j, k) * size / glm::dvec3(n - 1));
  // Corner c = bit0 x + bit1 y + bit2 z. Even cubes: centre tet {1,2,4,7}, corners cut at 0,3,5,6.
  constexpr std::array<std::array<int, 4>, 5> even{{{1, 2, 4, 7}, {0, 1, 2, 4}, {3, 1, 2, 7}, {5, 1, 4, 7}, {6, 2, 4, 7}}};
  constexpr std::array<std::array<int, 4>, 5> odd{{{0, 3, 5, 6}, {1, 0, 3, 5}, {2, 0, 3, 6}, {4, 0, 5, 6}, {7, 3, 5, 6}}};
  for (int k = 0; k + 1 < n.z; ++k)
    for (int j = 0; j + 1 < n.y; ++j)
      for (int i = 0; i + 1 < n.x; ++i)
        for (const auto& t : ((i + j + k) % 2 ? odd : even)) {
          glm::uvec4 tet;
          for (int c = 0; c < 4; ++c) tet[c] = id(i + (t[c] & 1), j + (t[c] >> 1 & 1), k + (t[c] >> 2 & 1));
          const glm::dvec3 a = m.position[tet[0]];
          if (glm::determinant(glm::dmat3(m.position[tet[1]] - a, m.position[tet[2]] - a, m.position[tet[3]] - a)) < 0)
            std::swap(tet[2], tet[3]);
          m.tets.push_back(tet);
        }
  return m;
}

inline mesh::TetMesh beamMesh() { return latticeMesh({4, 4, 11}, {0.3, 0.3, 1.0}); }

}  // namespace mfem::test
