#include "tet_locator.h"

#include "mesh_stats.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace mfem::mesh {

TetLocator::TetLocator(const TetMesh& mesh) : mesh_(mesh) {
  const Box b = boundingBox(mesh.position);
  const glm::dvec3 extent = glm::max(b.max - b.min, glm::dvec3(1e-300));
  const double volume = extent.x * extent.y * extent.z;
  cell_ = std::cbrt(volume / double(std::max<std::size_t>(mesh.tets.size(), 1)));
  cell_ = std::max({cell_, extent.x / 512.0, extent.y / 512.0, extent.z / 512.0});  // at most 512^3 cells
  origin_ = b.min;
  dims_ = glm::max(glm::ivec3(glm::ceil(extent / cell_)), glm::ivec3(1));
  const std::size_t cells = std::size_t(dims_.x) * dims_.y * dims_.z;
  std::vector<std::vector<std::uint32_t>> lists(cells);
  for (std::uint32_t t = 0; t < mesh.tets.size(); ++t) {
    glm::dvec3 lo = mesh.position[mesh.tets[t][0]], hi = lo;
    for (int a = 1; a < 4; ++a) {
      lo = glm::min(lo, mesh.position[mesh.tets[t][a]]);
      hi = glm::max(hi, mesh.position[mesh.tets[t][a]]);
    }
    const glm::ivec3 c0 = cellOf(lo), c1 = cellOf(hi);
    for (int z = c0.z; z <= c1.z; ++z)
      for (int y = c0.y; y <= c1.y; ++y)
        for (int x = c0.x; x <= c1.x; ++x) lists[(std::size_t(z) * dims_.y + y) * dims_.x + x].push_back(t);
  }
  cellOffset_.assign(1, 0);
  for (const auto& l : lists) {
    cellTets_.insert(cellTets_.end(), l.begin(), l.end());
    cellOffset_.push_back(std::uint32_t(cellTets_.size()));
  }
}

glm::ivec3 TetLocator::cellOf(const glm::dvec3& p) const {
  return glm::clamp(glm::ivec3(glm::floor((p - origin_) / cell_)), glm::ivec3(0), dims_ - 1);
}

glm::dvec4 TetLocator::barycentric(std::uint32_t t, const glm::dvec3& p) const {
  const glm::uvec4 c = mesh_.tets[t];
  const glm::dvec3 a = mesh_.position[c[0]];
  const glm::dmat3 E(mesh_.position[c[1]] - a, mesh_.position[c[2]] - a, mesh_.position[c[3]] - a);
  const glm::dvec3 w = glm::inverse(E) * (p - a);
  return {1.0 - w.x - w.y - w.z, w.x, w.y, w.z};
}

TetLocator::Hit TetLocator::locate(const glm::dvec3& p, double tolerance) const {
  Hit best;
  double bestScore = -std::numeric_limits<double>::infinity();
  const auto consider = [&](std::uint32_t t) {
    const glm::dvec4 w = barycentric(t, p);
    const double score = std::min({w.x, w.y, w.z, w.w});
    if (std::isfinite(score) && score > bestScore) {
      bestScore = score;
      best.tet = t;
      best.barycentric = w;
    }
  };
  // Rings of cells around p's own, until a ring beyond the first candidates has been searched.
  const glm::ivec3 home = cellOf(p);
  const int maxRing = std::max({dims_.x, dims_.y, dims_.z});
  int foundAt = -1;
  for (int r = 0; r <= maxRing && (foundAt < 0 || r <= foundAt + 1); ++r) {
    for (int z = home.z - r; z <= home.z + r; ++z)
      for (int y = home.y - r; y <= home.y + r; ++y)
        for (int x = home.x - r; x <= home.x + r; ++x) {
          if (std::max({std::abs(x - home.x), std::abs(y - home.y), std::abs(z - home.z)}) != r) continue;
          if (x < 0 || y < 0 || z < 0 || x >= dims_.x || y >= dims_.y || z >= dims_.z) continue;
          const std::size_t cell = (std::size_t(z) * dims_.y + y) * dims_.x + x;
          for (std::uint32_t e = cellOffset_[cell]; e < cellOffset_[cell + 1]; ++e) consider(cellTets_[e]);
        }
    if (bestScore >= -tolerance) break;  // inside a tet: nothing can beat it by more than rounding
    if (foundAt < 0 && std::isfinite(bestScore)) foundAt = r;
  }
  best.inside = bestScore >= -tolerance;
  return best;
}

}  // namespace mfem::mesh
