#pragma once
// The project's own liver-shaped organ (the paper's 1204-point liver is not public).
// Shape (generate_liver.cpp): the smooth intersection of a dome (the diaphragmatic surface,
// highest over the right lobe), a sloping plane (the flat inferior face) and a taper that narrows
// it towards the left: a wedge-shaped right lobe about 0.15 m high, a left lobe thinning to ~2 cm at
// its edge, 0.25 m wide (x, the patient's right at +x), 0.13 m deep (z, front at +z), 2.4 litres,
// metres, centred near the origin. Convex, so the closed surface is an icosphere (subdivided
// `subdivisions` times) projected radially onto the field's iso-surface; then TetGen fills it.
// scalar = distance to that surface divided by its maximum, in [0, 1] (0 on the boundary).
// Deterministic: the same options always give the same mesh.
#include "tet_mesh.h"
#include "tetrahedralize.h"

namespace mfem::mesh {

struct LiverOptions {
  int subdivisions = 3;          // icosphere levels: 3 -> 642 surface points, 1280 triangles
  double tetgenQuality = 1.5;    // TetGen -q
  double maxTetVolume = 1.2e-5;  // TetGen -a, m^3 (tuned: 1207 points / 4331 tets, the paper's 1204 / 3912)
};

// The implicit field: > 1 inside the organ, < 1 outside, 1 on its surface.
double liverField(const glm::dvec3& p);
// The closed, outward-oriented triangulated surface (throws MeshError for subdivisions outside 0..6).
SurfaceMesh liverSurface(int subdivisions);
TetMesh generateLiver(const LiverOptions& options = {});

}  // namespace mfem::mesh
