#pragma once
// CPU-side, once-per-mesh features the renderer needs (rest configuration; topology only where
// stated, so they stay valid while the GPU deforms the positions).
#include "mesh/boundary.h"
#include "mesh/tet_mesh.h"

#include <glm/glm.hpp>

#include <vector>

namespace mfem::render {

using mesh::boundaryFaces;  // the body's surface (mesh/boundary.h)

// Every distinct tet edge once, (i, j) with i < j, sorted. Topology only.
std::vector<glm::uvec2> uniqueEdges(const mesh::TetMesh& mesh);

// #V values in [0, 1]: each vertex's Euclidean distance (rest positions) to the nearest boundary
// triangle, divided by the largest such distance (all zeros when every vertex is on the surface).
// Cost O(#V x #faces); a few hundred ms for 20k tets.
std::vector<float> distanceToSurface(const mesh::TetMesh& mesh, const std::vector<glm::uvec3>& faces);

// Mean chord length 4 V / S of the rest body (Cauchy's formula: the mean length of the chords
// uniformly random lines cut from a convex body; for any body, the volume over the projected area
// averaged over directions), metres: the length an opacity per metre is scaled by. V = the tets'
// volume, S = the boundary faces' area; 0 for a mesh without volume.
double meanChord(const mesh::TetMesh& mesh, const std::vector<glm::uvec3>& faces);

// Axis-aligned bounds of the rest positions (lo, hi); lo = hi = 0 for an empty mesh.
std::pair<glm::vec3, glm::vec3> restBounds(const mesh::TetMesh& mesh);

// Rest positions as #V vec4 (xyz, w = 1): the layout the renderer reads from its position buffer.
std::vector<glm::vec4> restPositions4(const mesh::TetMesh& mesh);

}  // namespace mfem::render
