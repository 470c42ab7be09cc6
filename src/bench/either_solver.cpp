#include "bench/either_solver.h"

#include "mesh/mesh_stats.h"

#include <cmath>

namespace mfem::bench {

EitherSolver::EitherSolver(bool onGpu, const mesh::TetMesh& m, const sim::Settings& s, bool cpuWatchdog) {
  if (onGpu) gpu_ = std::make_unique<sim::gpu::GpuSolver>(m, s);
  else cpu_ = std::make_unique<sim::cpu::CpuSolver>(m, s, 0, cpuWatchdog);
}

int EitherSolver::step() {
  if (cpu_) {
    cpu_->step();
    return cpu_->substepsRun();
  }
  const sim::SubstepPlan plan = gpu_->substepPlan();
  gpu_->step(plan);
  glFinish();
  read_ = false;
  return plan.count;
}

int EitherSolver::planned() const { return cpu_ ? cpu_->substepsPerFrame() : gpu_->substepsPerFrame(); }

const sim::core::PointData& EitherSolver::pointData() const { return cpu_ ? cpu_->pointData() : gpu_->pointData(); }

const sim::Settings& EitherSolver::settings() const { return cpu_ ? cpu_->settings() : gpu_->settings(); }

const std::vector<glm::dvec3>& EitherSolver::position() const {
  if (cpu_) return cpu_->position();
  if (!read_) {
    x_ = gpu_->readPositions();
    read_ = true;
  }
  return x_;
}

std::size_t EitherSolver::invertedTets() const { return mesh::invertedTets(pointData().tets, position()); }

void EitherSolver::setState(const std::vector<glm::dvec3>& x, const std::vector<glm::dvec3>& v) {
  if (cpu_) return cpu_->setState(x, v);
  gpu_->setState(x, v);
  read_ = false;
}

void EitherSolver::setDrag(std::uint32_t p, const glm::dvec3& target, bool active) {
  if (cpu_) cpu_->setDrag(p, target, active);
  else gpu_->setDrag(p, target, active);
}

bool EitherSolver::stable() {
  if (cpu_ && cpu_->watchdogEvents() > 0) return false;
  if (gpu_) {
    gpu_->settleWatchdog();
    if (gpu_->watchdogEvents() > 0) return false;
  }
  for (const glm::dvec3& x : position())
    if (!std::isfinite(x.x + x.y + x.z)) return false;
  return true;
}

}  // namespace mfem::bench
