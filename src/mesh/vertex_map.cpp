#include "vertex_map.h"

#include "mesh_stats.h"
#include "remesh.h"
#include "tet_locator.h"

#include <stdexcept>

namespace mfem::mesh {

VertexMap mapVertices(const TetMesh& simulation, const std::vector<glm::dvec3>& render, double tolerance) {
  if (simulation.tets.empty()) throw std::invalid_argument("mapVertices: the simulation mesh has no tets");
  VertexMap map;
  map.point.resize(render.size());
  map.weight.resize(render.size());
  const std::vector<std::uint32_t> same = matchVertices(render, simulation.position, tolerance);
  const TetLocator locator(simulation);
  for (std::size_t v = 0; v < render.size(); ++v) {
    if (same[v] != kNoVertex) {
      map.point[v] = glm::uvec4(same[v]);
      map.weight[v] = {1.0, 0.0, 0.0, 0.0};
      ++map.coincident;
      continue;
    }
    const TetLocator::Hit hit = locator.locate(render[v]);
    map.point[v] = simulation.tets[hit.tet];
    map.weight[v] = hit.barycentric;
    ++(hit.inside ? map.inside : map.outside);
  }
  return map;
}

VertexMap mapVertices(const TetMesh& simulation, const TetMesh& render) {
  const Box b = boundingBox(render.position);
  return mapVertices(simulation, render.position, kCoincide * glm::length(b.max - b.min));
}

namespace {

// sum_a w_a values[p_a] of render vertex v.
template <class T>
T combine(const VertexMap& map, const std::vector<T>& values, std::size_t v) {
  T out(0);
  for (int a = 0; a < 4; ++a) out += map.weight[v][a] * values.at(map.point[v][a]);
  return out;
}

template <class T>
std::vector<T> combineAll(const VertexMap& map, const std::vector<T>& values) {
  std::vector<T> out(map.size());
  for (std::size_t v = 0; v < map.size(); ++v) out[v] = combine(map, values, v);
  return out;
}

}  // namespace

glm::dvec3 mappedPosition(const VertexMap& map, const std::vector<glm::dvec3>& x, std::size_t v) {
  return combine(map, x, v);
}

std::uint32_t carrier(const VertexMap& map, std::size_t v) {
  int best = 0;
  for (int a = 1; a < 4; ++a)
    if (map.weight[v][a] > map.weight[v][best]) best = a;
  return map.point[v][best];
}

std::vector<glm::dvec3> mapPositions(const VertexMap& map, const std::vector<glm::dvec3>& x) { return combineAll(map, x); }

std::vector<double> mapScalars(const VertexMap& map, const std::vector<double>& s) { return combineAll(map, s); }

}  // namespace mfem::mesh
