#pragma once
// CpuSolver: the double-precision reference of the meshless FEM step (DESIGN.md section 2), with no
// GL. It is the oracle for the GPU port (same precompute, same gather-form forces, same order of
// operations per substep) and the multi-core CPU baseline of the benchmarks.
//
// Per substep (dt_s = frame dt / n):
//   strain:    F_i, E_i, S_i, G_i for every point (parallel over i)
//   force:     f_p = G_p d_p + sum_{(k, d_kp) in R(p)} G_k d_kp (gather, parallel over p),
//              a_p = f_p / m_p + g - c v_p + drag; leap-frog kick-drift v += dt a, x += dt v;
//              then fixed points (x = X, v = 0), floor and sphere contacts.
// Each point writes only its own outputs, so results are bitwise identical for any thread count.
#include "mesh/tet_mesh.h"
#include "sim/cpu/precision.h"
#include "sim/cpu/precompute.h"
#include "sim/settings.h"

#include <cstdint>
#include <memory>
#include <vector>

namespace mfem::sim::cpu {

class ThreadPool;

class CpuSolver {
 public:
  // threads: 0 = all hardware threads, 1 = serial. Throws std::invalid_argument when the settings
  // are invalid (see validateSettings) or a fixed index is out of range.
  CpuSolver(mesh::TetMesh mesh, Settings settings, unsigned threads = 1);
  ~CpuSolver();
  CpuSolver(const CpuSolver&) = delete;
  CpuSolver& operator=(const CpuSolver&) = delete;

  // Apply new settings: kernel or support changes redo the precompute and restart from rest
  // (reset(); see sim::needsPrecompute), density rescales masses, fixed boxes/indices are
  // re-evaluated. Otherwise positions and velocities are kept.
  void setSettings(const Settings& settings);
  const Settings& settings() const { return settings_; }
  const PointData& pointData() const { return data_; }

  void step();                            // one frame: substepsPerFrame() substeps of dt / n
  void step(const Settings& settings);    // setSettings(settings) then step()
  void step(const SubstepPlan& plan);     // one frame of plan.count substeps of plan.dt (see substepPlan)
  // The frame's plan under a cap on substeps (<= 0: none), sim::planSubsteps of substepsPerFrame().
  SubstepPlan substepPlan(int maxSubsteps = 0) const;
  void substep(double dt);                // one leap-frog substep of dt seconds (> 0)
  void reset();                           // positions to rest, velocities to zero, drag off
  // How many times the state restarted from rest (reset(), including a new precompute's): a
  // snapshot taken before the count changed belongs to another start (sim/cpu/state_watchdog.h).
  std::size_t restarts() const { return restarts_; }

  // sim::stableDt / sim::substepsPerFrame (settings.h) of settings() with a = pointData().minSpacing
  // and maxStretch(): C * a / (c_p sqrt(stretchStiffening)), s, with c_p including kv;
  // settings().substeps when > 0, else max(1, ceil(dt / stableDt())).
  double stableDt() const;
  int substepsPerFrame() const;
  // Largest principal stretch of any point's F (1 at rest): from the last strain pass, re-measured
  // by setSettings (a new precompute reads the same positions with other neighbourhoods) and setState.
  double maxStretch() const { return maxStretch_; }

  // Drag `point` (and its neighbours, kernel-weighted) toward `target` (world, m) with
  // settings().dragStiffness, as Settings::dragStiffness describes: a new point (or the first call
  // after a release) is a new grab and fixes the centroid offset. active = false releases. Ignored
  // unless settings().drag. Throws std::out_of_range for a bad index.
  void setDrag(std::uint32_t point, const glm::dvec3& target, bool active);

  // State, world frame (#N each). setState throws std::invalid_argument on a size mismatch.
  const std::vector<Vec3>& position() const { return position_; }
  const std::vector<Vec3>& velocity() const { return velocity_; }
  void setState(std::vector<Vec3> position, std::vector<Vec3> velocity);
  const std::vector<std::uint8_t>& fixed() const { return fixed_; }  // 1 = fixed point

  // Energies at the current state, J. elastic = sum_i V_i * strainEnergyDensity_i (incl. the kv term);
  // gravity = -sum_i m_i g . x_i.
  double kineticEnergy() const;
  double elasticEnergy() const;
  double gravityEnergy() const;
  // Internal elastic forces at the current positions (gather form), N, #N.
  std::vector<Vec3> internalForces() const;
  // Per-point strain energy density, J/m^3, #N, from the last substep's strain pass (zeros before).
  const std::vector<double>& strainEnergyDensity() const { return energyDensity_; }

 private:
  void rebuild();
  void markFixed();
  void strainPass(const std::vector<Vec3>& x);
  void measureStretch();
  void forcePass(double dt);
  void applyContacts(std::uint32_t p);

  mesh::TetMesh mesh_;
  Settings settings_;
  PointData data_;
  std::unique_ptr<ThreadPool> pool_;
  std::vector<Vec3> position_, velocity_;
  std::vector<Mat3> forceMatrix_;    // G_i of the current substep
  std::vector<double> energyDensity_;
  std::vector<Real> stretch_;        // per point, largest principal stretch of F (last strain pass)
  Real maxStretch_ = 1.0;
  std::vector<std::uint8_t> fixed_;
  std::vector<Real> dragWeight_;     // per point, 0 = not dragged
  std::vector<std::uint32_t> dragHood_;  // the dragged point and its neighbours
  Vec3 dragTarget_{0.0};
  std::uint32_t dragPoint_ = 0;
  bool dragActive_ = false;
  std::size_t restarts_ = 0;
  Vec3 dragOffset_{0.0};             // dragCentroid() - x_p when the point was grabbed
  Vec3 dragCentroid() const;         // sum w_j m_j x_j / sum w_j m_j over the dragged neighbourhood
};

// Throws std::invalid_argument naming the field when E <= 0, nu outside [0, 0.5), density <= 0,
// damping < 0, kv < 0, support <= 0, dt <= 0, substeps < 0, cflSafety <= 0, a box with min > max,
// a sphere radius <= 0 or a floor friction < 0, or any non-finite number.
void validateSettings(const Settings& settings);

}  // namespace mfem::sim::cpu
