#pragma once
// RawMesh: what a reader hands to the shared validation pass, still as the file wrote it.
// finishMesh() is the only way a TetMesh is made from file data, so every format gets the same
// checks and fixes (see load_mesh.h).
#include "tet_mesh.h"

#include <array>
#include <cstdint>
#include <string>
#include <vector>

namespace mfem::mesh {

struct RawMesh {
  std::string file;                                // as given by the caller, used in messages
  std::vector<glm::dvec3> position;                // #V, file units
  std::vector<std::size_t> positionLine;           // #V, file line of each vertex (0 = none)
  std::vector<std::array<std::int64_t, 4>> tets;   // #T x 4 vertex numbers as written in the file
  std::vector<std::size_t> tetLine;                // #T, file line of each tet (0 = none)
  std::vector<double> scalar;                      // #V or empty
  std::int64_t indexBase = 0;                      // 0 or 1: what the file's vertex numbers start at
  MeshReport report;                               // skippedElements / reducedQuadraticTets
};

// Validates and fixes raw (see load_mesh.h for the list); throws MeshError("file:line: reason").
TetMesh finishMesh(RawMesh raw);

// Appends a vertex / tet with its line.
inline void addVertex(RawMesh& m, const glm::dvec3& p, std::size_t line) {
  m.position.push_back(p);
  m.positionLine.push_back(line);
}
inline void addTet(RawMesh& m, const std::array<std::int64_t, 4>& t, std::size_t line) {
  m.tets.push_back(t);
  m.tetLine.push_back(line);
}

}  // namespace mfem::mesh
