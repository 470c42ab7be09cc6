#pragma once
// The simulation points of a chosen resolution (scene key simulation.points; docs/DESIGN.md
// section 6, Simulation resolution), made from the body a tet mesh fills, apart from the mesh the viewer renders.
#include "tet_mesh.h"

#include <cstddef>
#include <string>

namespace mfem::mesh {

// About `points` simulation points filling `body` (within ~10 %):
//   points >= body's vertex count: remesh (TetGen from the body's own boundary, keeping every
//     boundary vertex, so those render vertices coincide with simulation points);
//   fewer: a subset of the body's vertices, one per cell of a uniform grid sized to give `points`
//     (the vertex nearest each cell's mean), tetrahedralised by TetGen (Delaunay) and carved to the
//     body: tets whose centroid lies outside every tet of `body` are dropped, and with them the
//     points no kept tet uses.
// name: for error messages. Throws MeshError (too few points, TetGen failure) or invalid_argument.
TetMesh resampleBody(const TetMesh& body, std::size_t points, const std::string& name);

// The smallest point count resampleBody accepts.
inline constexpr std::size_t kMinSimulationPoints = 8;

}  // namespace mfem::mesh
