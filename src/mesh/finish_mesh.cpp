#include "mesh_stats.h"
#include "raw_mesh.h"
#include "text_scanner.h"

#include <cmath>
#include <numeric>

namespace mfem::mesh {
namespace {

std::size_t lineOf(const std::vector<std::size_t>& lines, std::size_t i) { return i < lines.size() ? lines[i] : 0; }

void checkShapes(const RawMesh& m) {
  if (m.position.empty()) throwAt(m.file, 0, "the file has no vertices");
  if (m.tets.empty()) throwAt(m.file, 0, "the file has no tetrahedra");
  if (!m.scalar.empty() && m.scalar.size() != m.position.size())
    throwAt(m.file, 0, "the scalar field has " + std::to_string(m.scalar.size()) + " values for " +
                           std::to_string(m.position.size()) + " vertices");
  for (std::size_t i = 0; i < m.position.size(); ++i) {
    const glm::dvec3& p = m.position[i];
    if (!std::isfinite(p.x) || !std::isfinite(p.y) || !std::isfinite(p.z))
      throwAt(m.file, lineOf(m.positionLine, i), "vertex " + std::to_string(i) + " has a non-finite coordinate");
  }
  for (std::size_t i = 0; i < m.scalar.size(); ++i)
    if (!std::isfinite(m.scalar[i]))
      throwAt(m.file, lineOf(m.positionLine, i), "vertex " + std::to_string(i) + " has a non-finite scalar");
}

std::vector<glm::uvec4> checkedIndices(const RawMesh& m) {
  const auto nv = static_cast<std::int64_t>(m.position.size());
  std::vector<glm::uvec4> tets(m.tets.size());
  for (std::size_t t = 0; t < m.tets.size(); ++t)
    for (int k = 0; k < 4; ++k) {
      const std::int64_t v = m.tets[t][k] - m.indexBase;
      if (v < 0 || v >= nv)
        throwAt(m.file, lineOf(m.tetLine, t),
                "tetrahedron " + std::to_string(t) + " uses vertex " + std::to_string(m.tets[t][k]) +
                    " but the file has " + std::to_string(nv) + " vertices (" + std::to_string(m.indexBase) +
                    "-based)");
      tets[t][k] = static_cast<unsigned>(v);
    }
  return tets;
}

// Degenerate means |det| below this fraction of (bbox diagonal)^3: far below any real tet
// (the finest shared mesh is ~1e-6) and far above double rounding of exactly flat tets.
constexpr double kDegenerateRelativeDet = 1e-13;

void orient(const RawMesh& raw, TetMesh& mesh) {
  const Box box = boundingBox(mesh.position);
  const double diag = glm::length(box.max - box.min);
  const double minDet = kDegenerateRelativeDet * diag * diag * diag;
  for (std::size_t t = 0; t < mesh.tets.size(); ++t) {
    glm::uvec4& tet = mesh.tets[t];
    const double det = tetDeterminant(mesh, tet);
    if (!(std::abs(det) > minDet))
      throwAt(raw.file, lineOf(raw.tetLine, t),
              "tetrahedron " + std::to_string(t) + " is degenerate (zero volume; vertices " +
                  std::to_string(raw.tets[t][0]) + " " + std::to_string(raw.tets[t][1]) + " " +
                  std::to_string(raw.tets[t][2]) + " " + std::to_string(raw.tets[t][3]) + ")");
    if (det < 0.0) {
      std::swap(tet[1], tet[2]);
      ++mesh.report.flippedTets;
    }
  }
}

void dropUnreferenced(TetMesh& mesh) {
  constexpr unsigned kUnused = ~0u;
  std::vector<unsigned> newIndex(mesh.position.size(), kUnused);
  for (const auto& t : mesh.tets)
    for (int k = 0; k < 4; ++k) newIndex[t[k]] = 0;
  unsigned next = 0;
  for (std::size_t v = 0; v < newIndex.size(); ++v)
    if (newIndex[v] != kUnused) {
      newIndex[v] = next;
      mesh.position[next] = mesh.position[v];
      if (!mesh.scalar.empty()) mesh.scalar[next] = mesh.scalar[v];
      ++next;
    }
  mesh.report.droppedVertices = mesh.position.size() - next;
  mesh.position.resize(next);
  if (!mesh.scalar.empty()) mesh.scalar.resize(next);
  for (auto& t : mesh.tets)
    for (int k = 0; k < 4; ++k) t[k] = newIndex[t[k]];
}

unsigned findRoot(std::vector<unsigned>& parent, unsigned v) {
  while (parent[v] != v) v = parent[v] = parent[parent[v]];
  return v;
}

std::size_t countParts(const TetMesh& mesh) {
  std::vector<unsigned> parent(mesh.position.size());
  std::iota(parent.begin(), parent.end(), 0u);
  for (const auto& t : mesh.tets)
    for (int k = 1; k < 4; ++k) parent[findRoot(parent, t[k])] = findRoot(parent, t[0]);
  std::size_t parts = 0;
  for (unsigned v = 0; v < parent.size(); ++v) parts += findRoot(parent, v) == v;
  return parts;
}

}  // namespace

TetMesh finishMesh(RawMesh raw) {
  checkShapes(raw);
  TetMesh mesh;
  mesh.tets = checkedIndices(raw);
  mesh.position = raw.position;
  mesh.scalar = raw.scalar;
  mesh.report = raw.report;
  mesh.report.flippedTets = 0;
  orient(raw, mesh);
  dropUnreferenced(mesh);
  mesh.report.connectedParts = countParts(mesh);
  return mesh;
}

}  // namespace mfem::mesh
