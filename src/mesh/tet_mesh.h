#pragma once
// TetMesh: the one in-memory form of every volumetric mesh the program reads.
// No GL here: the mesh library is plain C++ (+GLM for vector types).
#include <glm/glm.hpp>

#include <cstddef>
#include <stdexcept>
#include <string>
#include <vector>

namespace mfem::mesh {

// What the readers fixed or noticed while loading (reported by `meshless-mesh info`).
struct MeshReport {
  std::size_t flippedTets = 0;          // negatively oriented tets whose vertices were swapped
  std::size_t droppedVertices = 0;      // vertices no tet referenced, removed
  std::size_t skippedElements = 0;      // non-tet elements (lines, triangles, hexes...) ignored
  std::size_t reducedQuadraticTets = 0; // 10-node tets reduced to their 4 corners
  std::size_t connectedParts = 1;       // connected components (sharing a vertex)
};

struct TetMesh {
  std::vector<glm::dvec3> position;  // #V rest positions, metres (whatever unit the file uses)
  std::vector<glm::uvec4> tets;      // #T x 4 indices into position, positively oriented:
                                     // det[b-a, c-a, d-a] > 0
  std::vector<double> scalar;        // #V per-vertex scalar, or empty when the file has none
  MeshReport report;
};

// Every reader failure: what() is "file:line: reason" (line 0 when no line applies).
class MeshError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

}  // namespace mfem::mesh
