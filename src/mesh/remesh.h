#pragma once
// Another tetrahedralisation of the body a tet mesh bounds, from its own boundary (TetGen): the
// refined meshes of the accuracy experiments and the simulation points of a chosen resolution.
#include "tet_mesh.h"
#include "tetrahedralize.h"

#include <cstdint>
#include <limits>
#include <string>
#include <vector>

namespace mfem::mesh {

// TetGen on mesh's boundary faces (quality bound 1.5) with the largest tet volume chosen so the
// result has about targetPoints vertices (within 10 % after at most 6 tries; never fewer than the
// surface's own vertices, which it keeps: TetGen may add Steiner points on the surface, it never
// moves or drops the input's). name: for error messages. Throws MeshError where tetrahedralize does.
// TetGen fills every region the boundary encloses: its tets whose centroid lies outside the body
// (in a cavity the mesh's own tets leave out) are dropped, with the points only they used.
// keepSurface: TetGen -Y, no Steiner points on the surface either, so every added point is inside
// (the simulation points' refinement: without it TetGen's quality bound puts most of a refined
// body's points on its surface, and such a point set sags too little; the C3D10 references keep the
// surface refinement, which a quadratic element uses).
// matchSurface (with keepSurface): before TetGen, every boundary edge longer than the spacing the
// volume bound gives (the edge of a regular tet of that volume) is bisected at its midpoint, longest
// first, so the surface is sampled as densely as the inside and keeps its exact shape (the new points
// lie on the input's faces). Without it a refined body keeps its coarse surface under a dense
// inside, and such a point set sags more with every refinement (docs/DESIGN.md section 6).
TetMesh remesh(const TetMesh& mesh, std::size_t targetPoints, const std::string& name, bool keepSurface = false,
               bool matchSurface = false);

// Bisects, longest first, every edge of `surface` longer than maxEdge at its midpoint (both triangles
// at the edge split in two, orientation kept) until none is: the same surface, sampled at most
// maxEdge apart along its edges. The input's vertices keep their indices; new ones follow.
SurfaceMesh subdivideSurface(const SurfaceMesh& surface, double maxEdge);

inline constexpr std::uint32_t kNoVertex = std::numeric_limits<std::uint32_t>::max();
// For each vertex of `from`, the vertex of `to` at the same position (within `tolerance`, file
// units), or kNoVertex. O((#from + #to) log #to).
std::vector<std::uint32_t> matchVertices(const std::vector<glm::dvec3>& from, const std::vector<glm::dvec3>& to,
                                         double tolerance);

}  // namespace mfem::mesh
