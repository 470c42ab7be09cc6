#pragma once
// loadMesh: read any supported volumetric or surface mesh into a TetMesh.
// The format is sniffed from the content (a ".vtk" may hold VTK XML), not trusted from the extension:
//   Quartet .tet, HAPT tetrahedral .off, TetGen .node/.ele (either file names the pair), gmsh .msh
//   (v1, 2.2 ASCII/binary, 4.1 ASCII), VTK legacy (ASCII/BINARY), VTK XML .vtu (ascii, base64,
//   base64+zlib), medit .mesh; surfaces (.obj, polygon .off, .stl ASCII/binary, .ply ASCII/binary)
//   are tetrahedralised through TetGen with `options`.
// Every format then goes through the same validation pass:
//   errors (MeshError "file:line: reason", nothing half-loaded): unreadable or non-numeric numbers,
//   non-finite coordinates, truncated files, wrong counts, vertex numbers out of range (with the tet
//   number, 0-based in file order), degenerate tets (|det| tiny relative to the bbox diagonal cubed),
//   no tets at all, counts a header claims that cannot fit in the file.
//   fixes (counted in TetMesh::report): negatively oriented tets get two vertices swapped; vertices
//   no tet uses are dropped (with their scalar); non-tet elements are skipped; 10-node tets keep
//   their 4 corners; connected parts (sharing a vertex) are counted.
// The per-vertex scalar is: .tet 4th column, .off s, the first TetGen point attribute, VTK point
// scalars (first 1-component SCALARS, else FIELD array), .vtu first 1-component PointData array.
#include "tet_mesh.h"

#include <filesystem>

namespace mfem::mesh {

struct LoadOptions {
  double tetgenQuality = 1.5;    // TetGen -q radius-edge bound for tetrahedralised surfaces
  double tetgenMaxVolume = 0.0;  // TetGen -a max tet volume (file units^3); 0 = none: the surface's
                                 // own resolution and the quality bound set the tet size
  bool tetgenKeepSurface = false;  // TetGen -Y: no Steiner points on the surface (its faces stay as given)
};

TetMesh loadMesh(const std::filesystem::path& file, const LoadOptions& options = {});

}  // namespace mfem::mesh
