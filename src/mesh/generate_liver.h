#pragma once
// The project's own liver-shaped organ (the seed paper's 1204-point liver is not public).
// Shape: a soft (blobby) union of three ellipsoids — a large right lobe, a thinner tapering left
// lobe and a small caudate lobe — about 0.25 m wide (x), 0.14 m high (y), 0.16 m deep (z), 2.4 litres, metres,
// centred near the origin. The closed surface is an icosphere (subdivided `subdivisions` times)
// projected radially onto the field's iso-surface, then TetGen fills it (quality bound, max volume).
// scalar = distance to that surface divided by its maximum, in [0, 1] (0 on the boundary).
// Deterministic: the same options always give the same mesh.
#include "tet_mesh.h"
#include "tetrahedralize.h"

namespace mfem::mesh {

struct LiverOptions {
  int subdivisions = 3;          // icosphere levels: 3 -> 642 surface points, 1280 triangles
  double tetgenQuality = 1.5;    // TetGen -q
  double maxTetVolume = 8e-6;    // TetGen -a, m^3 (tuned: 1112 points / 3924 tets, the seed's 1204 / 3912)
};

// The implicit field: > 1 inside the organ, < 1 outside, 1 on its surface.
double liverField(const glm::dvec3& p);
// The closed, outward-oriented triangulated surface (throws MeshError for subdivisions outside 0..6).
SurfaceMesh liverSurface(int subdivisions);
TetMesh generateLiver(const LiverOptions& options = {});

}  // namespace mfem::mesh
