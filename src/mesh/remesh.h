#pragma once
// Another tetrahedralisation of the body a tet mesh bounds, from its own boundary (TetGen): the
// refined meshes of the accuracy experiments and the simulation points of a chosen resolution.
#include "tet_mesh.h"

#include <cstdint>
#include <limits>
#include <string>
#include <vector>

namespace mfem::mesh {

// TetGen on mesh's boundary faces (quality bound 1.5) with the largest tet volume chosen so the
// result has about targetPoints vertices (within 10 % after at most 6 tries; never fewer than the
// surface's own vertices, which it keeps: TetGen may add Steiner points on the surface, it never
// moves or drops the input's). name: for error messages. Throws MeshError where tetrahedralize does.
// keepSurface: TetGen -Y, no Steiner points on the surface either, so every added point is inside
// (the simulation points' refinement: without it TetGen's quality bound puts most of a refined
// body's points on its surface, and such a point set sags too little; the C3D10 references keep the
// surface refinement, which a quadratic element uses).
TetMesh remesh(const TetMesh& mesh, std::size_t targetPoints, const std::string& name, bool keepSurface = false);

inline constexpr std::uint32_t kNoVertex = std::numeric_limits<std::uint32_t>::max();
// For each vertex of `from`, the vertex of `to` at the same position (within `tolerance`, file
// units), or kNoVertex. O((#from + #to) log #to).
std::vector<std::uint32_t> matchVertices(const std::vector<glm::dvec3>& from, const std::vector<glm::dvec3>& to,
                                         double tolerance);

}  // namespace mfem::mesh
