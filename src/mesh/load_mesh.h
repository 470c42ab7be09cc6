#pragma once
// loadMesh: read any supported volumetric or surface mesh into a TetMesh.
// The format is sniffed from the content (a ".vtk" may hold VTK XML), not trusted from the extension.
// Surface meshes (.obj, polygon .off, .stl, .ply) are tetrahedralised through TetGen.
// Throws MeshError("file:line: reason") on any bad input; never returns a half-loaded mesh.
#include "tet_mesh.h"

#include <filesystem>

namespace mfem::mesh {

struct LoadOptions {
  double tetgenQuality = 1.5;    // TetGen -q radius-edge bound for tetrahedralised surfaces
  double tetgenMaxVolume = 0.0;  // TetGen -a max tet volume; 0 = derived from the surface size
};

TetMesh loadMesh(const std::filesystem::path& file, const LoadOptions& options = {});

}  // namespace mfem::mesh
