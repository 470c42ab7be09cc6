#include "bench/sim_timing.h"

#include "gl/handles.h"
#include "mesh/generate_beam.h"
#include "sim/cpu/cpu_solver.h"
#include "sim/gpu/gpu_solver.h"

#include <algorithm>
#include <chrono>

namespace mfem::bench {

using Clock = std::chrono::steady_clock;

mesh::TetMesh latticeBeam(int n) {
  constexpr double kSpacing = 0.01;  // m
  const double side = kSpacing * (n - 1);
  return mesh::generateBeam(n, n, 4 * n, side, side, kSpacing * (4 * n - 1));
}

sim::Settings benchSettings() {
  sim::Settings s;
  s.material.E = 1.0e6;
  s.material.nu = 0.3;
  s.substepRule = sim::SubstepRule::Geometric;
  s.fixed.push_back({{-1.0, -1.0, -1.0}, {1.0, 1.0, 0.001}});
  return s;
}

namespace {

double seconds(Clock::time_point since) { return std::chrono::duration<double>(Clock::now() - since).count(); }

// Substeps in one timed batch: enough for ~0.3 s of work given a first estimate, at least 2.
int batchSize(double estimateSeconds) { return std::clamp(int(0.3 / std::max(estimateSeconds, 1e-6)), 2, 200); }

}  // namespace

double cpuMsPerSubstep(const mesh::TetMesh& mesh, const sim::Settings& settings, unsigned threads) {
  sim::cpu::CpuSolver solver(mesh, settings, threads);
  const double dt = solver.stableDt();
  auto t0 = Clock::now();
  solver.substep(dt);
  const int n = batchSize(seconds(t0));
  t0 = Clock::now();
  for (int s = 0; s < n; ++s) solver.substep(dt);
  return 1e3 * seconds(t0) / n;
}

GpuResult gpuTiming(const mesh::TetMesh& mesh, const sim::Settings& settings) {
  auto t0 = Clock::now();
  sim::gpu::GpuSolver solver(mesh, settings);
  GpuResult r;
  r.precomputeSeconds = seconds(t0);
  r.bytesPerPoint = double(solver.gpuBytes()) / double(solver.size());
  r.pairs = solver.pointData().neighbours.size();
  r.bytesPerSubstep = double(solver.bytesPerSubstep());
  const double dt = solver.stableDt();
  t0 = Clock::now();
  solver.substep(dt);  // warm-up: first use of the programs and buffers
  glFinish();
  const int n = batchSize(seconds(t0));
  gl::Query query(GL_TIME_ELAPSED);
  t0 = Clock::now();
  glBeginQuery(GL_TIME_ELAPSED, query.id());
  for (int s = 0; s < n; ++s) solver.substep(dt);
  glEndQuery(GL_TIME_ELAPSED);
  glFinish();
  r.wallMsPerSubstep = 1e3 * seconds(t0) / n;
  GLuint64 ns = 0;
  glGetQueryObjectui64v(query.id(), GL_QUERY_RESULT, &ns);  // waits: fine in a benchmark
  r.msPerSubstep = 1e-6 * double(ns) / n;
  return r;
}

}  // namespace mfem::bench
