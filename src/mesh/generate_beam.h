#pragma once
// The paper's beam: a lattice of nx*ny*nz points spanning [0,lx] x [0,ly] x [0,lz] (metres),
// point (i,j,k) at index i + nx*(j + ny*k). Each of the (nx-1)(ny-1)(nz-1) cubes is cut into 5 tets
// (one central, four corners); the cut alternates with the parity of i+j+k so that neighbouring
// cubes share their face diagonals and the mesh is conforming. `4 4 11 0.3 0.3 1.0` gives 176
// points and 450 tets. Throws MeshError(":0: ...") unless every n >= 2, every l > 0 and finite,
// and the lattice has at most 2^24 points.
#include "tet_mesh.h"

namespace mfem::mesh {

TetMesh generateBeam(int nx, int ny, int nz, double lx, double ly, double lz);

}  // namespace mfem::mesh
