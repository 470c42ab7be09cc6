#pragma once
// Tet meshes for the sim tests: a box lattice of n.x * n.y * n.z points spanning `size` from the
// origin, 5 tets per cube (mesh::generateBeam, the same generator as `meshless-mesh beam`).
// beamMesh() is the paper's beam: 4 x 4 x 11 points, 0.3 x 0.3 x 1.0 m along +z, 176 points, 450 tets.
#include "mesh/generate_beam.h"
#include "sim/core/precompute.h"

#include <glm/glm.hpp>

#include <cmath>
#include <random>
#include <vector>

namespace mfem::test {

inline mesh::TetMesh latticeMesh(glm::ivec3 n, glm::dvec3 size) {
  return mesh::generateBeam(n.x, n.y, n.z, size.x, size.y, size.z);
}

inline mesh::TetMesh beamMesh() { return latticeMesh({4, 4, 11}, {0.3, 0.3, 1.0}); }

// Rest positions under a smooth non-affine displacement of amplitude `amp` (m) plus random jitter of
// jitter * amp per coordinate (seeded): a generic deformed state for force and energy checks.
inline std::vector<glm::dvec3> deformedLattice(const sim::core::PointData& d, double amp, unsigned seed, double jitter) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  std::vector<glm::dvec3> x(d.size());
  for (std::size_t i = 0; i < d.size(); ++i) {
    const glm::dvec3 X = d.restPosition[i];
    x[i] = X + amp * glm::dvec3(std::sin(7 * X.y), X.x * X.z * 3, std::cos(5 * X.x) - 1) +
           jitter * amp * glm::dvec3(u(rng), u(rng), u(rng));
  }
  return x;
}

}  // namespace mfem::test
