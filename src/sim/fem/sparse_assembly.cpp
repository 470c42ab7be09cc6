#include "sim/fem/sparse_assembly.h"

#include <algorithm>
#include <stdexcept>

namespace mfem::fem {

namespace {
// Position in valuePtr() of entry (row, col); the pattern guarantees it exists.
std::int32_t valueIndex(const Eigen::SparseMatrix<double>& m, Eigen::Index row, Eigen::Index col) {
  const int* begin = m.innerIndexPtr() + m.outerIndexPtr()[col];
  const int* end = m.innerIndexPtr() + m.outerIndexPtr()[col + 1];
  const int* it = std::lower_bound(begin, end, static_cast<int>(row));
  if (it == end || *it != row) throw std::logic_error("sparse pattern is missing an entry");
  return static_cast<std::int32_t>(it - m.innerIndexPtr());
}
}  // namespace

AssemblyPattern buildAssemblyPattern(const std::vector<glm::uvec4>& tets, const std::vector<std::int32_t>& freeDof,
                                     Eigen::Index freeCount, Eigen::SparseMatrix<double>& matrix) {
  std::vector<Eigen::Triplet<double>> triplets;
  triplets.reserve(tets.size() * 144);
  for (const glm::uvec4& t : tets) {
    for (int a = 0; a < 4; ++a) {
      for (int b = 0; b < 4; ++b) {
        const std::int32_t ra = freeDof[t[a]], cb = freeDof[t[b]];
        if (ra < 0 || cb < 0) continue;
        for (int c = 0; c < 3; ++c) {
          for (int r = 0; r < 3; ++r) triplets.emplace_back(ra + r, cb + c, 0.0);
        }
      }
    }
  }
  matrix.resize(freeCount, freeCount);
  matrix.setFromTriplets(triplets.begin(), triplets.end());
  matrix.makeCompressed();

  AssemblyPattern pattern;
  pattern.slot.assign(tets.size() * 48, -1);
  for (std::size_t e = 0; e < tets.size(); ++e) {
    for (int a = 0; a < 4; ++a) {
      for (int b = 0; b < 4; ++b) {
        const std::int32_t ra = freeDof[tets[e][a]], cb = freeDof[tets[e][b]];
        if (ra < 0 || cb < 0) continue;
        for (int c = 0; c < 3; ++c) pattern.slot[(e * 16 + 4 * a + b) * 3 + c] = valueIndex(matrix, ra, cb + c);
      }
    }
  }
  pattern.diagonal.resize(static_cast<std::size_t>(freeCount));
  for (Eigen::Index i = 0; i < freeCount; ++i) pattern.diagonal[i] = valueIndex(matrix, i, i);
  return pattern;
}

}  // namespace mfem::fem
