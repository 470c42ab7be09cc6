#pragma once
// How a rendered mesh follows simulation points of another resolution (scene key simulation.points,
// docs/DESIGN.md section 6, Simulation resolution): every render vertex is an affine combination of at most four
// simulation points, x_v = sum_a w_a x_{p_a}, precomputed once at rest. A render vertex at the
// position of a simulation point takes it alone (weight 1: it moves exactly with it); one inside a
// simulation tet takes that tet's barycentric weights; one outside every tet (a coarse body cuts
// corners of the fine one) the weights of the tet it lies least outside of, extrapolated. All three
// reproduce every affine motion exactly (translations, rotations, uniform stretch).
#include "tet_mesh.h"

#include <cstdint>
#include <vector>

namespace mfem::mesh {

struct VertexMap {
  std::vector<glm::uvec4> point;   // #render vertices: simulation point indices (unused: repeated, weight 0)
  std::vector<glm::dvec4> weight;  // #render vertices: weights, sum 1
  std::size_t coincident = 0, inside = 0, outside = 0;  // how many render vertices were mapped each way
  std::size_t size() const { return point.size(); }
};

// render: rest positions of the rendered mesh; simulation: the simulation points' rest mesh.
// tolerance: how close (file units) a render vertex must be to a simulation point to coincide.
VertexMap mapVertices(const TetMesh& simulation, const std::vector<glm::dvec3>& render, double tolerance);
// The same with the tolerance every resampled body uses: kCoincide of the rendered mesh's bounding-box
// diagonal (the same vertex up to TetGen's unit-frame rounding).
inline constexpr double kCoincide = 1e-9;
VertexMap mapVertices(const TetMesh& simulation, const TetMesh& render);
// The same map applied to a per-point quantity of the simulation (positions, scalars); mappedPosition
// for one render vertex v.
glm::dvec3 mappedPosition(const VertexMap& map, const std::vector<glm::dvec3>& simulation, std::size_t v);
// The simulation point that carries render vertex v: the one it coincides with, else its largest
// weight's (what a grab of v drags).
std::uint32_t carrier(const VertexMap& map, std::size_t v);
std::vector<glm::dvec3> mapPositions(const VertexMap& map, const std::vector<glm::dvec3>& simulation);
std::vector<double> mapScalars(const VertexMap& map, const std::vector<double>& simulation);

}  // namespace mfem::mesh
