#include "bench/report_gpu.h"

#include "gl/gl.h"

#include <string>

namespace mfem::bench::report {
namespace {

std::string renderer() {
  const auto* text = reinterpret_cast<const char*>(glGetString(GL_RENDERER));
  return text ? text : "unknown GL renderer";
}

}  // namespace

glm::dvec3 readTipU(const sim::gpu::GpuSolver& solver, std::uint32_t tip) {
  float x[4] = {0, 0, 0, 0};  // positionBuffer(): #N x vec4 (x, y, z, 0)
  glGetNamedBufferSubData(solver.positionBuffer().id(), GLintptr(sizeof x) * GLintptr(tip), sizeof x, x);
  return glm::dvec3(x[0], x[1], x[2]) - solver.pointData().restPosition[tip];
}

Run runMeshlessGpu(sim::gpu::GpuSolver& solver, std::uint32_t tip, double dt, double duration, double sampleEvery) {
  return runSampled(
      [&](long n) {
        for (long i = 0; i < n; ++i) solver.substep(dt);
        glFinish();  // benchmark only: the batch counts once the GPU has finished it
      },
      [&] { return readTipU(solver, tip); }, dt, duration, sampleEvery);
}

Settled settleMeshlessGpu(sim::gpu::GpuSolver& solver, std::uint32_t tip, double relTolerance, double maxTime) {
  Settled out = settleFrames(
      [&] {
        solver.step();
        glFinish();
      },
      [&] { return readTipU(solver, tip); }, solver.settings().dt, relTolerance, maxTime);
  out.substepsPerFrame = solver.substepsPerFrame();
  return out;
}

bool gpuIsSoftware() {
  const std::string r = renderer();
  return r.find("llvmpipe") != std::string::npos || r.find("softpipe") != std::string::npos ||
         r.find("swrast") != std::string::npos;
}

std::string gpuDeviceName() {
  return gpuIsSoftware() ? "llvmpipe (software GL on the CPU cores)" : renderer();
}

}  // namespace mfem::bench::report
