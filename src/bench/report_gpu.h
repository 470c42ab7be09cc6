#pragma once
// The meshless runs of report_runs.h on the GPU solver (sim::gpu::GpuSolver, float32 transform
// feedback). Every function needs a current GL 4.5 context (gl::HeadlessContext) for the solver's
// whole life. Timing is honest for an asynchronous API: each timed batch of substeps (or frame)
// ends with glFinish inside the timer, and the tip is read back (one vec4, glGetNamedBufferSubData)
// only at the sampling times, outside the timer.
#include "bench/report_runs.h"
#include "sim/gpu/gpu_solver.h"

#include <cstdint>
#include <string>

namespace mfem::bench::report {

// Tip displacement x - X (m, world frame) read back from the current position buffer (a stall).
glm::dvec3 readTipU(const sim::gpu::GpuSolver& solver, std::uint32_t tip);

// runMeshless / settleMeshless on the GPU: same sampling, same rest rule.
Run runMeshlessGpu(sim::gpu::GpuSolver& solver, std::uint32_t tip, double dt, double duration, double sampleEvery);
Settled settleMeshlessGpu(sim::gpu::GpuSolver& solver, std::uint32_t tip, double relTolerance, double maxTime);

// "llvmpipe (software GL on the CPU cores)" for Mesa's software rasteriser, else the GL renderer
// string, for table labels and figure footers. Needs the current context.
std::string gpuDeviceName();
// True when the current context is a software rasteriser (llvmpipe, softpipe, swrast).
bool gpuIsSoftware();

}  // namespace mfem::bench::report
