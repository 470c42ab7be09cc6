#pragma once
// CpuSimulation: Simulation over the double-precision CpuSolver, with the same numerical watchdog
// as the GPU backend (sim::cpu::StateWatchdog after every frame). Picking is done on the CPU state
// (it is in host memory already): the point nearest the ray (like the GPU pick pass), if it lies
// within kPickRadius mean edges of the ray; a press farther from the body grabs nothing.
#include "app/simulation.h"
#include "gl/handles.h"
#include "sim/cpu/cpu_solver.h"
#include "sim/cpu/state_watchdog.h"

#include <optional>

namespace mfem::app {

class CpuSimulation final : public Simulation {
 public:
  CpuSimulation(const mesh::TetMesh& mesh, const sim::Settings& settings);
  const char* backendName() const override { return "cpu"; }
  std::size_t pointCount() const override { return solver_.position().size(); }
  void step(const sim::Settings& settings, int maxSubsteps) override;
  void reset() override;
  int substepsPerFrame() const override { return solver_.substepsPerFrame(); }
  sim::SubstepPlan substepPlan(int maxSubsteps) const override { return solver_.substepPlan(maxSubsteps); }
  void setPickRay(const glm::vec3& origin, const glm::vec3& dir, bool down) override;
  const gl::Buffer& positionBuffer() override;
  render::ScalarView scalarBuffer() override;
  void setPointScalar(PointScalar which) override;
  std::size_t watchdogEvents() const override { return watchdog_.events(); }
  std::string watchdogCause() const override { return watchdog_.lastCause(); }
  std::string stateProblem() const override;
  Summary summary() override;
  std::vector<glm::dvec3> readPositions() override { return solver_.position(); }
  const sim::cpu::CpuSolver& solver() const { return solver_; }
  std::optional<std::uint32_t> grabbed() const { return grabbed_; }

 private:
  void upload();

  sim::cpu::CpuSolver solver_;
  sim::cpu::StateWatchdog watchdog_;  // checks every frame (host memory), as the GPU one does
  std::optional<std::uint32_t> grabbed_;
  double grabDepth_ = 0.0;  // distance along the ray at the grab, m
  gl::Buffer positions_, scalars_;
  PointScalar scalar_ = PointScalar::StrainEnergy;
  bool uploaded_ = false;   // GL buffers hold the current state
};

// Grab radius around the ray in mean tet edges: generous, so a click on the silhouette grabs.
inline constexpr double kPickRadius = 2.0;

}  // namespace mfem::app
