#pragma once
// Fixed-pattern assembly of per-tet 3x3 blocks into a sparse matrix over the free DOFs, so that each
// step only rewrites values (no triplets, no sorting). DOF layout: vertex v owns 3 consecutive DOFs
// starting at freeDof[v], or none when freeDof[v] < 0 (fixed).
#include <Eigen/Core>
#include <Eigen/SparseCore>
#include <glm/glm.hpp>

#include <cstdint>
#include <vector>

namespace mfem::fem {

struct AssemblyPattern {
  // #T x 16 blocks (4a+b) x 3 columns: index into the matrix's valuePtr() of row freeDof[a]'s entry in
  // column freeDof[b] + c; the 3 rows of the block follow it contiguously. -1 when a or b is fixed.
  std::vector<std::int32_t> slot;
  std::vector<std::int32_t> diagonal;  // #free DOFs: index of each diagonal entry in valuePtr()
};

// Builds the pattern and a matrix (freeCount x freeCount, column-major, compressed, values zero) with
// one 3x3 block for every pair of free vertices sharing a tet. freeDof has #V entries.
AssemblyPattern buildAssemblyPattern(const std::vector<glm::uvec4>& tets, const std::vector<std::int32_t>& freeDof,
                                     Eigen::Index freeCount, Eigen::SparseMatrix<double>& matrix);

// Adds block (row block a, column block b) of tet t: matrix += block at the pattern's slots.
inline void addBlock(const AssemblyPattern& pattern, std::size_t tet, int a, int b, const Eigen::Matrix3d& block,
                     double* values) {
  const std::int32_t* s = &pattern.slot[(tet * 16 + 4 * a + b) * 3];
  if (s[0] < 0) return;
  for (int c = 0; c < 3; ++c) {
    for (int r = 0; r < 3; ++r) values[s[c] + r] += block(r, c);
  }
}

}  // namespace mfem::fem
