#include "render/mesh_features.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <map>

namespace mfem::render {

namespace {

// Squared distance from p to triangle (a, b, c) (Ericson, Real-Time Collision Detection 5.1.5).
double pointTriangleDistance2(const glm::dvec3& p, const glm::dvec3& a, const glm::dvec3& b, const glm::dvec3& c) {
  const glm::dvec3 ab = b - a, ac = c - a, ap = p - a;
  const double d1 = glm::dot(ab, ap), d2 = glm::dot(ac, ap);
  auto d2to = [&](const glm::dvec3& q) { return glm::dot(p - q, p - q); };
  if (d1 <= 0 && d2 <= 0) return d2to(a);
  const glm::dvec3 bp = p - b;
  const double d3 = glm::dot(ab, bp), d4 = glm::dot(ac, bp);
  if (d3 >= 0 && d4 <= d3) return d2to(b);
  const double vc = d1 * d4 - d3 * d2;
  if (vc <= 0 && d1 >= 0 && d3 <= 0) return d2to(a + ab * (d1 / (d1 - d3)));
  const glm::dvec3 cp = p - c;
  const double d5 = glm::dot(ab, cp), d6 = glm::dot(ac, cp);
  if (d6 >= 0 && d5 <= d6) return d2to(c);
  const double vb = d5 * d2 - d1 * d6;
  if (vb <= 0 && d2 >= 0 && d6 <= 0) return d2to(a + ac * (d2 / (d2 - d6)));
  const double va = d3 * d6 - d5 * d4;
  if (va <= 0 && (d4 - d3) >= 0 && (d5 - d6) >= 0)
    return d2to(b + (c - b) * ((d4 - d3) / ((d4 - d3) + (d5 - d6))));
  const double denom = 1.0 / (va + vb + vc);
  return d2to(a + ab * (vb * denom) + ac * (vc * denom));
}

}  // namespace

std::vector<glm::uvec2> uniqueEdges(const mesh::TetMesh& mesh) {
  std::vector<glm::uvec2> edges;
  edges.reserve(mesh.tets.size() * 6);
  for (const glm::uvec4& t : mesh.tets)
    for (int i = 0; i < 4; ++i)
      for (int j = i + 1; j < 4; ++j) edges.emplace_back(std::min(t[i], t[j]), std::max(t[i], t[j]));
  auto less = [](const glm::uvec2& a, const glm::uvec2& b) { return a.x != b.x ? a.x < b.x : a.y < b.y; };
  std::sort(edges.begin(), edges.end(), less);
  edges.erase(std::unique(edges.begin(), edges.end()), edges.end());
  return edges;
}

std::vector<float> distanceToSurface(const mesh::TetMesh& mesh, const std::vector<glm::uvec3>& faces) {
  const std::vector<std::uint8_t> onSurface = mesh::boundaryVertices(faces, mesh.position.size());
  std::vector<double> distance(mesh.position.size(), 0.0);
  double largest = 0.0;
  for (std::size_t v = 0; v < mesh.position.size(); ++v) {
    if (onSurface[v]) continue;
    double best = std::numeric_limits<double>::max();
    for (const glm::uvec3& f : faces)
      best = std::min(best, pointTriangleDistance2(mesh.position[v], mesh.position[f.x], mesh.position[f.y],
                                                   mesh.position[f.z]));
    distance[v] = std::sqrt(best);
    largest = std::max(largest, distance[v]);
  }
  std::vector<float> normalised(distance.size(), 0.0f);
  if (largest > 0.0)
    for (std::size_t v = 0; v < distance.size(); ++v) normalised[v] = float(distance[v] / largest);
  return normalised;
}

double meanChord(const mesh::TetMesh& mesh, const std::vector<glm::uvec3>& faces) {
  double area = 0.0;
  for (const glm::uvec3& f : faces)
    area += 0.5 * glm::length(glm::cross(mesh.position[f.y] - mesh.position[f.x], mesh.position[f.z] - mesh.position[f.x]));
  double volume = 0.0;  // |det| / 6 per tet: imported meshes may mix orientations
  for (const glm::uvec4& t : mesh.tets) {
    const glm::dvec3 a = mesh.position[t.x];
    volume += std::abs(glm::dot(mesh.position[t.y] - a, glm::cross(mesh.position[t.z] - a, mesh.position[t.w] - a))) / 6.0;
  }
  return area > 0.0 ? 4.0 * volume / area : 0.0;
}

std::pair<glm::vec3, glm::vec3> restBounds(const mesh::TetMesh& mesh) {
  if (mesh.position.empty()) return {glm::vec3(0), glm::vec3(0)};
  glm::dvec3 lo = mesh.position.front(), hi = lo;
  for (const glm::dvec3& p : mesh.position) {
    lo = glm::min(lo, p);
    hi = glm::max(hi, p);
  }
  return {glm::vec3(lo), glm::vec3(hi)};
}

std::vector<glm::vec4> restPositions4(const mesh::TetMesh& mesh) {
  std::vector<glm::vec4> out;
  out.reserve(mesh.position.size());
  for (const glm::dvec3& p : mesh.position) out.emplace_back(glm::vec3(p), 1.0f);
  return out;
}

}  // namespace mfem::render
