#pragma once
// Uniform-grid neighbour search: all points within radius r of a query, in O(1) cells per query for
// bounded point density (cell size = the largest radius asked for). No O(N^2) anywhere.
#include "sim/core/precision.h"

#include <cstdint>
#include <vector>

namespace mfem::sim::core {

class NeighbourGrid {
 public:
  // points: #N positions (m); cellSize > 0 (m). Throws std::invalid_argument if cellSize <= 0.
  NeighbourGrid(const std::vector<Vec3>& points, Real cellSize);
  // Indices j != self with |points[j] - centre| < radius, sorted ascending, appended to out
  // (cleared first). Any radius works; radius <= cellSize visits 27 cells.
  void query(const Vec3& centre, Real radius, std::uint32_t self, std::vector<std::uint32_t>& out) const;

 private:
  const std::vector<Vec3>& points_;
  Real cell_;
  Vec3 origin_;
  glm::ivec3 dims_;
  std::vector<std::uint32_t> cellStart_, cellPoints_;  // CSR of points per cell
};

}  // namespace mfem::sim::core
