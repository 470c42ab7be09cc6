#pragma once
// CpuSimulation: Simulation over the double-precision CpuSolver with its watchdog on (the GPU
// backend's rule, sim::cpu::StateWatchdog after every frame) and its own picking (CpuSolver::
// setPickRay: the point nearest the ray within sim::kPickRadius mean edges of it). It uploads
// the state to GL buffers when the renderer asks for them after a frame.
#include "app/simulation.h"
#include "gl/handles.h"
#include "sim/cpu/cpu_solver.h"

namespace mfem::app {

class CpuSimulation final : public Simulation {
 public:
  // stabilizationScale: sim::cpu::CpuSolver's.
  CpuSimulation(const mesh::TetMesh& mesh, const sim::Settings& settings, double stabilizationScale = 1.0);
  const char* backendName() const override { return "cpu"; }
  std::size_t pointCount() const override { return solver_.position().size(); }
  void step(const sim::Settings& settings, int maxSubsteps) override;
  void reset() override;
  int substepsPerFrame() const override { return solver_.substepsPerFrame(); }
  sim::SubstepPlan substepPlan(int maxSubsteps) const override { return solver_.substepPlan(maxSubsteps); }
  void setPickRay(const glm::vec3& origin, const glm::vec3& dir, bool down) override {
    solver_.setPickRay(glm::dvec3(origin), glm::dvec3(dir), down);
  }
  const gl::Buffer& positionBuffer() override;
  render::ScalarView scalarBuffer() override;
  const gl::Buffer& pickRecord() override;
  void setPointScalar(PointScalar which) override;
  double stabilizationScale() const override { return solver_.pointData().stabilizationScale; }
  std::size_t shellPoints() const override { return solver_.pointData().shellPoints.size(); }
  std::size_t watchdogEvents() const override { return solver_.watchdogEvents(); }
  std::optional<std::size_t> invertedTets() const override { return solver_.invertedTets(); }
  std::string watchdogCause() const override { return solver_.watchdogCause(); }
  std::string stateProblem() const override;
  Summary summary() override;
  std::vector<glm::dvec3> readPositions() override { return solver_.position(); }
  PointFields readPointFields(const std::vector<glm::dvec3>& position) override;
  const sim::cpu::CpuSolver& solver() const { return solver_; }
  sim::cpu::CpuSolver& solver() { return solver_; }

 private:
  void uploadPositions();
  void uploadScalars();

  sim::cpu::CpuSolver solver_;
  gl::Buffer positions_, scalars_, pickRecord_;
  PointScalar scalar_ = PointScalar::StrainEnergy;
  bool positionsUploaded_ = false, scalarsUploaded_ = false;  // the GL buffers hold the current state's
};

}  // namespace mfem::app
