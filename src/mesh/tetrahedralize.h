#pragma once
// Surface -> volume through TetGen's library (tetgenio + tetrahedralize, switches "pq<Q>a<V>Q").
#include "load_mesh.h"
#include "tet_mesh.h"

#include <string>
#include <vector>

namespace mfem::mesh {

// A closed triangulated surface: #V positions (file units), #F x 3 indices into position.
// Polygons are fan-triangulated by the readers.
struct SurfaceMesh {
  std::vector<glm::dvec3> position;
  std::vector<glm::uvec3> triangles;
};

// Tetrahedralises the volume the closed surface bounds. Vertices no triangle uses are removed
// first. options.tetgenQuality is TetGen's radius-edge bound (>= 1.1 is accepted);
// options.tetgenMaxVolume the largest tet volume (file units cubed), 0 = no bound (the surface's own
// resolution and the quality bound set the tet size). TetGen runs in a child process (see tetgen_child.h). Throws MeshError("file:0: ...") when the surface is empty, open or
// self-intersecting (TetGen refuses it) or the options are out of range. The result has passed finishMesh.
TetMesh tetrahedralize(const SurfaceMesh& surface, const LoadOptions& options, const std::string& file);

}  // namespace mfem::mesh
