#pragma once
// Point location in a tet mesh: which tet holds a point, and its barycentric coordinates there
// (the simulation-resolution mapping, vertex_map.h, and the carving of a coarsened body, resample.h).
#include "tet_mesh.h"

#include <cstdint>
#include <vector>

namespace mfem::mesh {

class TetLocator {
 public:
  // mesh's tets must be positively oriented (every TetMesh is). O(#T) to build: a uniform grid of
  // about one tet per cell over the tets' bounding boxes.
  explicit TetLocator(const TetMesh& mesh);

  struct Hit {
    std::uint32_t tet = 0;
    glm::dvec4 barycentric{0.0};  // weights of the tet's 4 corners, sum 1 (negative ones: outside)
    bool inside = false;          // every weight >= -tolerance
  };
  // The tet holding p (inside = true), or else the tet p lies least outside of (the largest smallest
  // weight, a scale-free measure: -d / height for a point d beyond a face), whose weights then
  // extrapolate. tolerance: relative (1e-9 accepts points on faces).
  Hit locate(const glm::dvec3& p, double tolerance = 1e-9) const;
  // Barycentric weights of p in tet t (affine: sum_a w_a X_a = p for every p).
  glm::dvec4 barycentric(std::uint32_t t, const glm::dvec3& p) const;

 private:
  const TetMesh& mesh_;
  glm::dvec3 origin_{0.0};
  double cell_ = 1.0;
  glm::ivec3 dims_{1};
  std::vector<std::uint32_t> cellOffset_, cellTets_;  // CSR: cell -> tets whose box touches it
  glm::ivec3 cellOf(const glm::dvec3& p) const;
};

}  // namespace mfem::mesh
