#include "remesh.h"

#include "boundary.h"
#include "mesh_stats.h"
#include "raw_mesh.h"
#include "tet_locator.h"
#include "tetrahedralize.h"

#include <algorithm>
#include <cmath>
#include <map>
#include <tuple>

namespace mfem::mesh {

SurfaceMesh subdivideSurface(const SurfaceMesh& surface, double maxEdge) {
  SurfaceMesh out = surface;
  if (!(maxEdge > 0.0)) return out;
  using Edge = std::pair<std::uint32_t, std::uint32_t>;
  const auto edge = [](std::uint32_t a, std::uint32_t b) { return a < b ? Edge{a, b} : Edge{b, a}; };
  const auto length = [&](const Edge& e) { return glm::length(out.position[e.second] - out.position[e.first]); };
  std::map<Edge, std::vector<std::uint32_t>> faces;  // edge -> the triangles at it
  const auto attach = [&](std::uint32_t t) {
    for (int k = 0; k < 3; ++k) faces[edge(out.triangles[t][k], out.triangles[t][(k + 1) % 3])].push_back(t);
  };
  const auto detach = [&](std::uint32_t t) {
    for (int k = 0; k < 3; ++k) {
      std::vector<std::uint32_t>& at = faces[edge(out.triangles[t][k], out.triangles[t][(k + 1) % 3])];
      at.erase(std::remove(at.begin(), at.end(), t), at.end());
    }
  };
  for (std::uint32_t t = 0; t < out.triangles.size(); ++t) attach(t);
  std::multimap<double, Edge, std::greater<>> queue;  // longest first
  for (const auto& [e, at] : faces)
    if (length(e) > maxEdge) queue.emplace(length(e), e);
  while (!queue.empty()) {
    const Edge e = queue.begin()->second;
    queue.erase(queue.begin());
    const auto it = faces.find(e);
    if (it == faces.end() || it->second.empty()) continue;  // already split
    const std::uint32_t m = std::uint32_t(out.position.size());
    out.position.push_back(0.5 * (out.position[e.first] + out.position[e.second]));
    const std::vector<std::uint32_t> at = it->second;
    for (const std::uint32_t t : at) {
      detach(t);
      glm::uvec3 tri = out.triangles[t];
      int k = 0;  // the corner where the edge starts, in the triangle's own order
      while (edge(tri[k], tri[(k + 1) % 3]) != e) ++k;
      const std::uint32_t a = tri[k], b = tri[(k + 1) % 3], c = tri[(k + 2) % 3];
      out.triangles[t] = glm::uvec3(a, m, c);
      out.triangles.push_back(glm::uvec3(m, b, c));
      attach(t);
      attach(std::uint32_t(out.triangles.size() - 1));
      for (const Edge& f : {edge(a, m), edge(m, b), edge(m, c)})
        if (length(f) > maxEdge) queue.emplace(length(f), f);
    }
    faces.erase(e);
  }
  return out;
}

namespace {

// The tets of `filled` whose centroid lies in `body`, or `filled` itself when all do. TetGen fills
// every region the boundary faces enclose, so a body with cavities comes back solid: SOFA's bunny
// has two voids its tets leave out, and TetGen on its boundary holds 1.43x its volume.
TetMesh carveToBody(TetMesh filled, const TetLocator& body, const std::string& name) {
  std::vector<std::size_t> kept;
  for (std::size_t t = 0; t < filled.tets.size(); ++t) {
    glm::dvec3 centroid(0.0);
    for (int a = 0; a < 4; ++a) centroid += 0.25 * filled.position[filled.tets[t][a]];
    if (body.locate(centroid).inside) kept.push_back(t);
  }
  if (kept.size() == filled.tets.size()) return filled;
  if (kept.empty()) throw MeshError(name + ":0: no tet TetGen made lies in the body");
  RawMesh raw;
  raw.file = name;
  for (const glm::dvec3& p : filled.position) addVertex(raw, p, 0);
  for (const std::size_t t : kept) {
    const glm::uvec4 c = filled.tets[t];
    addTet(raw, {c[0], c[1], c[2], c[3]}, 0);
  }
  return finishMesh(std::move(raw));  // drops the points only carved tets used
}

}  // namespace

TetMesh remesh(const TetMesh& mesh, std::size_t targetPoints, const std::string& name, bool keepSurface,
               bool matchSurface) {
  const TetLocator body(mesh);
  const SurfaceMesh boundary{mesh.position, boundaryFaces(mesh)};
  // The edge of a regular tet of volume v: sqrt(2) a^3 / 12 = v.
  const auto spacing = [](double v) { return std::cbrt(6.0 * std::sqrt(2.0) * v); };
  // A quality TetGen mesh has about 5.5 tets per vertex; the first guess fills the volume with
  // targetPoints vertices' worth of tets, later ones scale the bound by the count they missed by.
  // Only the points TetGen adds inside follow the volume bound, as 1 / bound: the update scales it
  // by the ratio of those it made to those the target leaves after the surface's own.
  constexpr double kTetsPerPoint = 5.5, kAccepted = 0.1;
  constexpr int kTries = 6;
  LoadOptions options;
  options.tetgenKeepSurface = keepSurface;
  options.tetgenMaxVolume = meshVolume(mesh) / (kTetsPerPoint * double(std::max<std::size_t>(targetPoints, 1)));
  const bool matched = keepSurface && matchSurface;
  SurfaceMesh surface = matched ? subdivideSurface(boundary, spacing(options.tetgenMaxVolume)) : boundary;
  // The kept surface's own vertices (the unmatched update below; its surface never changes).
  const std::vector<std::uint8_t> onSurface = boundaryVertices(boundary.triangles, boundary.position.size());
  const double surfacePoints = double(std::count(onSurface.begin(), onSurface.end(), 1));
  TetMesh best = carveToBody(tetrahedralize(surface, options, name), body, name);
  TetMesh last = best;
  for (int i = 1; i < kTries; ++i) {
    if (std::abs(double(best.position.size()) / double(targetPoints) - 1.0) <= kAccepted) break;
    if (matched) {
      // Surface and inside both scale as the spacing: the whole count as 1 / bound.
      options.tetgenMaxVolume *= double(last.position.size()) / double(targetPoints);
      surface = subdivideSurface(boundary, spacing(options.tetgenMaxVolume));
    } else {
      const double wanted = std::max(1.0, double(targetPoints) - surfacePoints);
      const double made = std::max(1.0, double(last.position.size()) - surfacePoints);
      options.tetgenMaxVolume *= made / wanted;
    }
    last = carveToBody(tetrahedralize(surface, options, name), body, name);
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
