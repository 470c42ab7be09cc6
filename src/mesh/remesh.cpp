#include "remesh.h"

#include "boundary.h"
#include "mesh_stats.h"
#include "tetrahedralize.h"

#include <algorithm>
#include <cmath>
#include <map>
#include <tuple>

namespace mfem::mesh {

TetMesh remesh(const TetMesh& mesh, std::size_t targetPoints, const std::string& name, bool keepSurface) {
  const SurfaceMesh surface{mesh.position, boundaryFaces(mesh)};
  // A quality TetGen mesh has about 5.5 tets per vertex; the first guess fills the volume with
  // targetPoints vertices' worth of tets, later ones scale the bound by the count they missed by.
  // Only the points TetGen adds inside follow the volume bound, as 1 / bound: the update scales it
  // by the ratio of those it made to those the target leaves after the surface's own.
  constexpr double kTetsPerPoint = 5.5, kAccepted = 0.1;
  constexpr int kTries = 6;
  const std::vector<std::uint8_t> onSurface = boundaryVertices(surface.triangles, mesh.position.size());
  const double surfacePoints = double(std::count(onSurface.begin(), onSurface.end(), 1));
  LoadOptions options;
  options.tetgenKeepSurface = keepSurface;
  options.tetgenMaxVolume = meshVolume(mesh) / (kTetsPerPoint * double(std::max<std::size_t>(targetPoints, 1)));
  TetMesh best = tetrahedralize(surface, options, name);
  TetMesh last = best;
  for (int i = 1; i < kTries; ++i) {
    if (std::abs(double(best.position.size()) / double(targetPoints) - 1.0) <= kAccepted) break;
    const double wanted = std::max(1.0, double(targetPoints) - surfacePoints);
    const double made = std::max(1.0, double(last.position.size()) - surfacePoints);
    options.tetgenMaxVolume *= made / wanted;
    last = tetrahedralize(surface, options, name);
    const auto miss = [&](const TetMesh& m) { return std::abs(double(m.position.size()) - double(targetPoints)); };
    if (miss(last) < miss(best)) best = last;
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
