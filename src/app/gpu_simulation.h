#pragma once
// GpuSimulation: Simulation over sim::gpu::GpuSolver (needs a current GL 4.5 context for its
// whole life). step() and setPickRay() only issue GL commands; summary() and readPositions() are
// the solver's explicit readbacks (summary marks and export only).
#include "app/simulation.h"
#include "sim/gpu/gpu_solver.h"

namespace mfem::app {

class GpuSimulation final : public Simulation {
 public:
  // stabilizationScale: sim::gpu::GpuSolver's.
  GpuSimulation(const mesh::TetMesh& mesh, const sim::Settings& settings, double stabilizationScale = 1.0)
      : solver_(mesh, settings, stabilizationScale) {}
  const char* backendName() const override { return "gpu"; }
  std::size_t pointCount() const override { return solver_.size(); }
  void step(const sim::Settings& settings, int maxSubsteps) override {
    if (!(settings == solver_.settings())) solver_.setSettings(settings);
    solver_.step(solver_.substepPlan(maxSubsteps));
  }
  void reset() override { solver_.reset(); }
  int substepsPerFrame() const override { return solver_.substepsPerFrame(); }
  sim::SubstepPlan substepPlan(int maxSubsteps) const override { return solver_.substepPlan(maxSubsteps); }
  const gl::Buffer& pickRecord() override { return solver_.pickRecordBuffer(); }
  void setPickRay(const glm::vec3& origin, const glm::vec3& dir, bool down) override {
    solver_.setPickRay(glm::dvec3(origin), glm::dvec3(dir), down);
  }
  const gl::Buffer& positionBuffer() override { return solver_.positionBuffer(); }
  void setPointScalar(PointScalar which) override { scalar_ = which; }
  render::ScalarView scalarBuffer() override { return solver_.scalarView(scalar_); }
  double stabilizationScale() const override { return solver_.pointData().stabilizationScale; }
  std::size_t shellPoints() const override { return solver_.pointData().shellPoints.size(); }
  std::size_t watchdogEvents() const override { return solver_.watchdogEvents(); }
  std::optional<std::size_t> invertedTets() const override { return solver_.invertedTets(); }
  std::string watchdogCause() const override { return solver_.watchdogCause(); }
  void settleWatchdog() override { solver_.settleWatchdog(); }
  Summary summary() override;
  std::vector<glm::dvec3> readPositions() override { return solver_.readPositions(); }
  PointFields readPointFields(const std::vector<glm::dvec3>& position) override;
  const sim::gpu::GpuSolver& solver() const { return solver_; }
  sim::gpu::GpuSolver& solver() { return solver_; }

 private:
  sim::gpu::GpuSolver solver_;
  PointScalar scalar_ = PointScalar::StrainEnergy;
};

}  // namespace mfem::app
