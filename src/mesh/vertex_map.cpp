#include "vertex_map.h"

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

std::vector<glm::dvec3> mapPositions(const VertexMap& map, const std::vector<glm::dvec3>& x) {
  std::vector<glm::dvec3> out(map.size());
  for (std::size_t v = 0; v < map.size(); ++v)
    for (int a = 0; a < 4; ++a) out[v] += map.weight[v][a] * x.at(map.point[v][a]);
  return out;
}

std::vector<double> mapScalars(const VertexMap& map, const std::vector<double>& s) {
  std::vector<double> out(map.size(), 0.0);
  for (std::size_t v = 0; v < map.size(); ++v)
    for (int a = 0; a < 4; ++a) out[v] += map.weight[v][a] * s.at(map.point[v][a]);
  return out;
}

}  // namespace mfem::mesh
