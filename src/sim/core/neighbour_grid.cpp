#include "sim/core/neighbour_grid.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace mfem::sim::core {

NeighbourGrid::NeighbourGrid(const std::vector<Vec3>& points, Real cellSize)
    : points_(points), cell_(cellSize) {
  if (!(cellSize > 0.0)) throw std::invalid_argument("NeighbourGrid: cell size must be > 0");
  Vec3 lo(0.0), hi(0.0);
  if (!points.empty()) lo = hi = points[0];
  for (const Vec3& p : points) {
    lo = glm::min(lo, p);
    hi = glm::max(hi, p);
  }
  origin_ = lo;
  dims_ = glm::ivec3(glm::floor((hi - lo) / cell_)) + 1;
  const std::size_t cells = std::size_t(dims_.x) * dims_.y * dims_.z;
  cellStart_.assign(cells + 1, 0);
  std::vector<std::uint32_t> cellOf(points.size());
  for (std::size_t i = 0; i < points.size(); ++i) {
    const glm::ivec3 c = glm::min(glm::ivec3((points[i] - origin_) / cell_), dims_ - 1);
    cellOf[i] = std::uint32_t((std::size_t(c.z) * dims_.y + c.y) * dims_.x + c.x);
    ++cellStart_[cellOf[i] + 1];
  }
  for (std::size_t c = 0; c < cells; ++c) cellStart_[c + 1] += cellStart_[c];
  cellPoints_.resize(points.size());
  std::vector<std::uint32_t> fill(cellStart_.begin(), cellStart_.end() - 1);
  for (std::size_t i = 0; i < points.size(); ++i) cellPoints_[fill[cellOf[i]]++] = std::uint32_t(i);
}

void NeighbourGrid::query(const Vec3& centre, Real radius, std::uint32_t self,
                          std::vector<std::uint32_t>& out) const {
  out.clear();
  const glm::ivec3 lo = glm::max(glm::ivec3(glm::floor((centre - radius - origin_) / cell_)), 0);
  const glm::ivec3 hi =
      glm::min(glm::ivec3(glm::floor((centre + radius - origin_) / cell_)), dims_ - 1);
  const Real r2 = radius * radius;
  for (int z = lo.z; z <= hi.z; ++z)
    for (int y = lo.y; y <= hi.y; ++y)
      for (int x = lo.x; x <= hi.x; ++x) {
        const std::size_t c = (std::size_t(z) * dims_.y + y) * dims_.x + x;
        for (std::uint32_t k = cellStart_[c]; k < cellStart_[c + 1]; ++k) {
          const std::uint32_t j = cellPoints_[k];
          const Vec3 d = points_[j] - centre;
          if (j != self && glm::dot(d, d) < r2) out.push_back(j);
        }
      }
  std::sort(out.begin(), out.end());
}

}  // namespace mfem::sim::core
