#include "remesh.h"

#include "boundary.h"
#include "mesh_stats.h"
#include "tetrahedralize.h"

#include <algorithm>
#include <cmath>
#include <map>
#include <tuple>

namespace mfem::mesh {

TetMesh remesh(const TetMesh& mesh, std::size_t targetPoints, const std::string& name) {
  const SurfaceMesh surface{mesh.position, boundaryFaces(mesh)};
  // A quality TetGen mesh has about 5.5 tets per vertex; the first guess fills the volume with
  // targetPoints vertices' worth of tets, later ones scale the bound by the count they missed by.
  constexpr double kTetsPerPoint = 5.5, kAccepted = 0.1;
  constexpr int kTries = 4;
  LoadOptions options;
  options.tetgenMaxVolume = meshVolume(mesh) / (kTetsPerPoint * double(std::max<std::size_t>(targetPoints, 1)));
  TetMesh best = tetrahedralize(surface, options, name);
  for (int i = 1; i < kTries; ++i) {
    const double ratio = double(best.position.size()) / double(targetPoints);
    if (std::abs(ratio - 1.0) <= kAccepted) break;
    options.tetgenMaxVolume *= ratio;  // interior points go as 1 / max volume
    TetMesh next = tetrahedralize(surface, options, name);
    const auto miss = [&](const TetMesh& m) { return std::abs(double(m.position.size()) - double(targetPoints)); };
    if (miss(next) < miss(best)) best = std::move(next);
  }
  return best;
}

std::vector<std::uint32_t> matchVertices(const std::vector<glm::dvec3>& from, const std::vector<glm::dvec3>& to,
                                         double tolerance) {
  // A hash grid of cell `tolerance`: a match lies in the 27 cells around a point's own.
  const double cell = std::max(tolerance, 1e-300);
  const auto key = [&](const glm::dvec3& p) {
    return std::make_tuple(std::int64_t(std::floor(p.x / cell)), std::int64_t(std::floor(p.y / cell)),
                           std::int64_t(std::floor(p.z / cell)));
  };
  std::map<std::tuple<std::int64_t, std::int64_t, std::int64_t>, std::vector<std::uint32_t>> grid;
  for (std::uint32_t i = 0; i < to.size(); ++i) grid[key(to[i])].push_back(i);
  std::vector<std::uint32_t> match(from.size(), kNoVertex);
  for (std::size_t i = 0; i < from.size(); ++i) {
    const auto [x, y, z] = key(from[i]);
    double best = tolerance * tolerance;
    for (std::int64_t dx = -1; dx <= 1; ++dx)
      for (std::int64_t dy = -1; dy <= 1; ++dy)
        for (std::int64_t dz = -1; dz <= 1; ++dz) {
          const auto it = grid.find({x + dx, y + dy, z + dz});
          if (it == grid.end()) continue;
          for (const std::uint32_t j : it->second) {
            const glm::dvec3 d = to[j] - from[i];
            if (const double d2 = glm::dot(d, d); d2 <= best) best = d2, match[i] = j;
          }
        }
  }
  return match;
}

}  // namespace mfem::mesh
