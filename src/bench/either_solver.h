#pragma once
// EitherSolver: the CPU reference or the GPU path behind the few calls the benches make of both
// (bench_substeps.cpp, report_extreme.cpp). The GPU path's positions are read back only when asked
// for (a bench, not the viewer's frame loop).
#include "mesh/tet_mesh.h"
#include "sim/cpu/cpu_solver.h"
#include "sim/gpu/gpu_solver.h"

#include <cstddef>
#include <cstdint>
#include <memory>
#include <vector>

namespace mfem::bench {

class EitherSolver {
 public:
  // cpuWatchdog: give the CPU solver its watchdog (the GPU path always has its own).
  EitherSolver(bool onGpu, const mesh::TetMesh& m, const sim::Settings& s, bool cpuWatchdog = false);
  bool onGpu() const { return gpu_ != nullptr; }
  sim::cpu::CpuSolver* cpu() const { return cpu_.get(); }  // null on the GPU path

  // One frame; the substeps it ran (the GPU path runs its plan's count, its clock shortening them
  // where the state stiffens within the frame). Waits for the GPU (glFinish): a wall clock around
  // it times the frame.
  int step();
  int planned() const;  // the next frame's count (substepsPerFrame)
  const sim::core::PointData& pointData() const;
  const sim::Settings& settings() const;
  // The positions after the last frame (the GPU path reads them back once after each frame asked).
  const std::vector<glm::dvec3>& position() const;
  std::size_t invertedTets() const;  // render tets with negative deformed volume at position()
  void setState(const std::vector<glm::dvec3>& x, const std::vector<glm::dvec3>& v);
  void setDrag(std::uint32_t p, const glm::dvec3& target, bool active);
  // No watchdog event and a finite state (the GPU's last check waited for).
  bool stable();

 private:
  std::unique_ptr<sim::cpu::CpuSolver> cpu_;
  std::unique_ptr<sim::gpu::GpuSolver> gpu_;
  mutable std::vector<glm::dvec3> x_;  // the GPU path's positions, when read
  mutable bool read_ = false;
};

}  // namespace mfem::bench
