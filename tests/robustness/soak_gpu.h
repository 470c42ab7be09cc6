#pragma once
// The soak's GPU body (soak.h): the GPU solver with its own watchdog, as the viewer's GPU backend
// runs it. Needs a current OpenGL 4.5 context. The soak reads positions and velocities back after
// every frame (a test's readback; the viewer never does) and settles the watchdog's check of the
// frame, so each restore is counted on the frame it happened.
#include "mesh/tet_mesh.h"
#include "sim/core/settings.h"
#include "soak.h"

#include <memory>

namespace mfem::test {

std::unique_ptr<SoakBody> makeGpuSoakBody(const mesh::TetMesh& mesh, const sim::Settings& settings);

}  // namespace mfem::test
