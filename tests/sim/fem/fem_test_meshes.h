#pragma once
// Small meshes built in code for the FEM tests: a box of nx x ny x nz hexahedra, each split into the
// 6 Kuhn tets around its main diagonal, all positively oriented.
#include "mesh/load_mesh.h"
#include "mesh/tet_mesh.h"
#include "sim/fem/beam_files.h"

#include <glm/glm.hpp>

#include <algorithm>
#include <array>
#include <cstdint>
#include <filesystem>
#include <vector>

namespace mfem::fem::test {

inline mesh::TetMesh makeBoxMesh(int nx, int ny, int nz, glm::dvec3 size) {
  mesh::TetMesh m;
  auto id = [&](int i, int j, int k) { return static_cast<unsigned>((i * (ny + 1) + j) * (nz + 1) + k); };
  for (int i = 0; i <= nx; ++i)
    for (int j = 0; j <= ny; ++j)
      for (int k = 0; k <= nz; ++k) m.position.push_back(size * glm::dvec3(i, j, k) / glm::dvec3(nx, ny, nz));
  std::array<int, 3> axes{0, 1, 2};
  for (int i = 0; i < nx; ++i)
    for (int j = 0; j < ny; ++j)
      for (int k = 0; k < nz; ++k) {
        std::sort(axes.begin(), axes.end());
        do {
          glm::ivec3 c(i, j, k);
          std::array<unsigned, 4> t{};
          t[0] = id(c.x, c.y, c.z);
          for (int s = 0; s < 3; ++s) {
            c[axes[s]] += 1;
            t[s + 1] = id(c.x, c.y, c.z);
          }
          const glm::dvec3 a = m.position[t[0]];
          if (glm::dot(glm::cross(m.position[t[1]] - a, m.position[t[2]] - a), m.position[t[3]] - a) < 0.0)
            std::swap(t[2], t[3]);
          m.tets.emplace_back(t[0], t[1], t[2], t[3]);
        } while (std::next_permutation(axes.begin(), axes.end()));
      }
  return m;
}

// Vertices with x == 0 (the clamped end of a cantilever along +x).
inline std::vector<std::uint32_t> verticesAtXZero(const mesh::TetMesh& m) {
  std::vector<std::uint32_t> fixed;
  for (std::size_t i = 0; i < m.position.size(); ++i)
    if (m.position[i].x == 0.0) fixed.push_back(static_cast<std::uint32_t>(i));
  return fixed;
}

// A cantilever of shared/data/beam_benchmark: node = the .node file; .fix0 and .tip beside it.
struct Beam {
  mesh::TetMesh mesh;
  std::vector<std::uint32_t> fixed;
  std::uint32_t tip = 0;
};
inline Beam loadBeam(const std::filesystem::path& node) {
  Beam b;
  b.mesh = mesh::loadMesh(node);
  std::filesystem::path side = node;
  b.fixed = readVertexList(side.replace_extension(".fix0"), b.mesh.position.size());
  b.tip = readTipVertex(side.replace_extension(".tip"), b.mesh.position.size());
  return b;
}

}  // namespace mfem::fem::test
