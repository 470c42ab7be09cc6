#pragma once
// Timing of the meshless step on lattice beams, shared by `meshless-bench sim` and
// `meshless-bench gpu`. Benchmarks only: GPU batches end with glFinish and wait for their queries.
#include "mesh/tet_mesh.h"
#include "sim/core/settings.h"

#include <cstddef>

namespace mfem::bench {

// n x n x 4n points, 1 cm spacing (5 tets per cube).
mesh::TetMesh latticeBeam(int n);
// E = 1 MPa, nu = 0.3, clamped at z = 0; the geometric substep rule (any stable dt times the same,
// and a Lanczos estimate of a 1M-point body would cost more than the measurement).
sim::Settings benchSettings();

struct GpuResult {
  double wallMsPerSubstep = 0.0;  // batch + glFinish, wall clock
  double msPerSubstep = 0.0;      // GL_TIME_ELAPSED around the batch
  double bytesPerPoint = 0.0;     // GPU storage the solver owns / #points
  double bytesPerSubstep = 0.0;   // GpuSolver::bytesPerSubstep: what one substep reads and writes
  double precomputeSeconds = 0.0;
  std::size_t pairs = 0;
};
// One warm-up substep, then a batch of ~0.3 s. Needs a current GL 4.5 context.
GpuResult gpuTiming(const mesh::TetMesh& mesh, const sim::Settings& settings);
// The CPU reference's ms per substep with `threads` threads.
double cpuMsPerSubstep(const mesh::TetMesh& mesh, const sim::Settings& settings, unsigned threads);

}  // namespace mfem::bench
