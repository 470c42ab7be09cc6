#include "resample.h"

#include "mesh_stats.h"
#include "raw_mesh.h"
#include "remesh.h"
#include "tet_locator.h"
#include "tetgen_child.h"

#include <algorithm>
#include <cmath>
#include <map>
#include <tuple>

namespace mfem::mesh {
namespace {

using Cell = std::tuple<std::int64_t, std::int64_t, std::int64_t>;

// One vertex per occupied cell of size `cell`: the one nearest the mean of the cell's vertices.
std::vector<std::uint32_t> clusterVertices(const std::vector<glm::dvec3>& x, const glm::dvec3& origin, double cell) {
  std::map<Cell, std::vector<std::uint32_t>> cells;
  for (std::uint32_t i = 0; i < x.size(); ++i) {
    const glm::dvec3 c = glm::floor((x[i] - origin) / cell);
    cells[{std::int64_t(c.x), std::int64_t(c.y), std::int64_t(c.z)}].push_back(i);
  }
  std::vector<std::uint32_t> chosen;
  chosen.reserve(cells.size());
  for (const auto& [key, members] : cells) {
    glm::dvec3 mean(0.0);
    for (const std::uint32_t i : members) mean += x[i];
    mean /= double(members.size());
    std::uint32_t best = members[0];
    for (const std::uint32_t i : members)
      if (glm::length(x[i] - mean) < glm::length(x[best] - mean)) best = i;
    chosen.push_back(best);
  }
  std::sort(chosen.begin(), chosen.end());
  return chosen;
}

// The tet's mean ratio 12 (3 V)^(2/3) / sum of squared edges: 1 for a regular tet, 0 for a flat one.
double meanRatio(const glm::dvec3 (&p)[4]) {
  const double volume = std::abs(glm::determinant(glm::dmat3(p[1] - p[0], p[2] - p[0], p[3] - p[0]))) / 6.0;
  double squares = 0.0;
  for (int a = 0; a < 4; ++a)
    for (int b = a + 1; b < 4; ++b) squares += glm::dot(p[a] - p[b], p[a] - p[b]);
  return squares > 0.0 ? 12.0 * std::pow(3.0 * volume, 2.0 / 3.0) / squares : 0.0;
}

// Delaunay tets below this mean ratio are dropped: slivers hold almost no volume but, in the tet
// stabilisation, a stiffness that grows as 1 / height and would cut the stable substep by an order
// of magnitude. TetGen's own quality meshes of the shared organs reach ~0.05-0.2.
constexpr double kMinMeanRatio = 0.2;

TetMesh coarsen(const TetMesh& body, std::size_t target, const std::string& name) {
  const Box b = boundingBox(body.position);
  const double diagonal = glm::length(b.max - b.min);
  // The cell for `target` clusters: start from the volume per point, then scale by the miss.
  double cell = std::cbrt(meshVolume(body) / double(target));
  std::vector<std::uint32_t> chosen = clusterVertices(body.position, b.min, cell);
  constexpr int kTries = 12;
  constexpr double kAccepted = 0.05;
  for (int i = 0; i < kTries && std::abs(double(chosen.size()) / double(target) - 1.0) > kAccepted; ++i) {
    cell *= std::cbrt(double(chosen.size()) / double(target));
    chosen = clusterVertices(body.position, b.min, cell);
  }
  if (chosen.size() < kMinSimulationPoints)
    throw MeshError(name + ":0: simulation.points: " + std::to_string(target) + " leaves " +
                    std::to_string(chosen.size()) + " points, fewer than " + std::to_string(kMinSimulationPoints));
  // TetGen's Delaunay tetrahedralisation of the chosen points (unit frame, as tetrahedralize does).
  const glm::dvec3 centre = 0.5 * (b.min + b.max);
  std::vector<double> xyz;
  for (const std::uint32_t i : chosen)
    for (int k = 0; k < 3; ++k) xyz.push_back((body.position[i][k] - centre[k]) / diagonal);
  constexpr int kTimeoutSeconds = 300;
  const TetgenOutput out = runTetgen(xyz, {}, "Q", name, kTimeoutSeconds);
  // Carve: keep the tets whose centroid lies in the body, and that are not flat.
  const TetLocator inBody(body);
  RawMesh raw;
  raw.file = name;
  for (std::size_t i = 0; i < out.xyz.size() / 3; ++i) {
    raw.position.push_back(centre + diagonal * glm::dvec3(out.xyz[3 * i], out.xyz[3 * i + 1], out.xyz[3 * i + 2]));
    raw.positionLine.push_back(0);
  }
  for (const auto& t : out.tets) {
    const glm::dvec3 p[4] = {raw.position[t[0]], raw.position[t[1]], raw.position[t[2]], raw.position[t[3]]};
    if (meanRatio(p) < kMinMeanRatio) continue;
    if (!inBody.locate(0.25 * (p[0] + p[1] + p[2] + p[3])).inside) continue;
    raw.tets.push_back({t[0], t[1], t[2], t[3]});
    raw.tetLine.push_back(0);
  }
  if (raw.tets.empty()) throw MeshError(name + ":0: simulation.points: no tet of the coarsened points lies in the body");
  // TetGen returns the input points first and in order: snap them back to the body's exact vertices
  // (the unit frame's round trip moves them by rounding), so render vertices coincide exactly.
  for (std::size_t k = 0; k < chosen.size() && k < raw.position.size(); ++k) raw.position[k] = body.position[chosen[k]];
  return finishMesh(std::move(raw));  // drops the points no kept tet uses, orients the tets
}

}  // namespace

TetMesh resampleBody(const TetMesh& body, std::size_t points, const std::string& name) {
  if (body.tets.empty()) throw MeshError(name + ":0: simulation.points: the body has no tets");
  if (points < kMinSimulationPoints)
    throw MeshError(name + ":0: simulation.points: " + std::to_string(points) + " is fewer than " +
                    std::to_string(kMinSimulationPoints));
  if (points >= body.position.size()) return remesh(body, points, name, /*keepSurface=*/true, /*matchSurface=*/true);
  return coarsen(body, points, name);
}

}  // namespace mfem::mesh
