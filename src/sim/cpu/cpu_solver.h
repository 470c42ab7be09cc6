#pragma once
// CpuSolver: the double-precision reference of the meshless FEM step (docs/DESIGN.md section 2), with no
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
#include "mesh/vertex_map.h"
#include "sim/core/precision.h"
#include "sim/core/precompute.h"
#include "sim/core/rest_spectrum.h"
#include "sim/core/settings.h"
#include "sim/core/step_policy.h"
#include "sim/core/stiffness_rows.h"

#include <cstdint>
#include <memory>
#include <optional>
#include <string>
#include <vector>

namespace mfem::sim::cpu {

// The CPU runner executes the backend-neutral core (sim/core) in double, with no kernel of its own.
using namespace core;  // NOLINT(google-build-using-namespace): cpu is the core's runner

class StateWatchdog;

class CpuSolver {
 public:
  // threads: 0 = all hardware threads, 1 = serial. watchdog: step() ends with the numerical
  // watchdog's check (sim/cpu/state_watchdog.h), as GpuSolver::step() does; off by default, since a
  // reference run must show a blow-up rather than restore it. Throws std::invalid_argument when
  // the settings are invalid (see validateSettings) or a fixed index is out of range.
  // stabilizationScale: PointData::stabilizationScale of every precompute (coarsenedStabilizationScale
  // for points coarser than the loaded mesh; in (0, 1], else std::invalid_argument).
  CpuSolver(mesh::TetMesh mesh, Settings settings, unsigned threads = 1, bool watchdog = false,
            double stabilizationScale = 1.0);
  ~CpuSolver();
  CpuSolver(const CpuSolver&) = delete;
  CpuSolver& operator=(const CpuSolver&) = delete;

  // Apply new settings: kernel or support changes redo the precompute and restart from rest
  // (reset(); see sim::needsPrecompute), a new material.stabilization restarts from rest
  // (sim::needsRestart), density rescales masses, fixed boxes/indices are
  // re-evaluated. Otherwise positions and velocities are kept.
  void setSettings(const Settings& settings);
  const Settings& settings() const { return settings_; }
  const PointData& pointData() const { return data_; }

  void step();                            // one frame: substepsPerFrame() substeps of dt / n (+ watchdog)
  void step(const Settings& settings);    // setSettings(settings) then step()
  // plan.count substeps of plan.dt (see substepPlan), then the watchdog's check when it is on. Under
  // the automatic rule (settings().substeps == 0) the rest of the frame is re-split after any
  // substep whose strain pass measured a stretch that needs a shorter step (sim::inFrameStableDt), up to
  // kReplanBudget x plan.count substeps and never past plan.cap when the plan has one (a frame past
  // the budget simulates less time); otherwise the frame's time stays plan.count * plan.dt.
  // substepsRun() says how many ran. A frame that re-split holds its mean step (relaxing by
  // sim::kHeldDecay a frame): the next plans count at least what covers the frame's planned time at it,
  // substepsRun() when the frame ran it all, as the GPU's substep clock holds a shortened frame's
  // count over its simulated fraction (substepsPerFrame() and substepPlan() include it;
  // CpuSolver.ReSplitStepIsHeldAcrossFrames).
  void step(const SubstepPlan& plan);
  static constexpr int kReplanBudget = 16;
  int substepsRun() const { return substepsRun_; }
  // The frame's plan under a cap on substeps (<= 0: none), sim::planSubsteps of substepsPerFrame().
  SubstepPlan substepPlan(int maxSubsteps = 0) const;
  void substep(double dt);                // one leap-frog substep of dt seconds (> 0)
  void reset();                           // positions to rest, velocities to zero, drag off
  // How many times the state restarted from rest (reset(), including a new precompute's): a
  // snapshot taken before the count changed belongs to another start (sim/cpu/state_watchdog.h).
  std::size_t restarts() const { return restarts_; }

  // sim::stableDtAt / sim::substepsPerFrameAt (step_policy.h) of settings() with stabilityScale()
  // and stiffening(): settings().substeps when > 0, else max(1, ceil(dt / stableDt())).
  double stableDt() const;
  int substepsPerFrame() const;
  // a = pointData().minSpacing and, under the spectral rule, omega_max^2 at rest (core::RestSpectrum:
  // estimated on first use after a precompute or a nu / kv change, ~2 x 60 force evaluations;
  // scaled for E and density). Throws std::runtime_error where stableDt does.
  StabilityScale stabilityScale() const;
  // The step policy (sim/core/step_policy.h) of settings() and this discretisation.
  StepPolicy policy() const;
  // Largest principal stretch of any point's F (1 at rest): from the last strain pass, 1 after a
  // reset (a new precompute restarts from rest), re-measured by setState (a strain pass).
  double maxStretch() const { return maxStretch_; }
  // The state's stiffening for the plan (core::rowStiffening of the last strain pass's per-point
  // stretchStiffening; 1 at rest, at most stretchStiffening(maxStretch())), gathered on first use
  // after each strain pass; the in-frame re-split uses core::guardStiffening, its per-point bound,
  // and where that would shorten the step the lower core::rowRiseStiffening at each point's stretch
  // one more substep on (sim::guardStretch).
  double stiffening() const;

  // Drag `point` (and its neighbours, kernel-weighted) toward `target` (world, m) with
  // settings().dragStiffness, as Settings::dragStiffness describes: a new point (or the first call
  // after a release) is a new grab and fixes the centroid offset. active = false releases. Ignored
  // unless settings().drag. Throws std::out_of_range for a bad index.
  void setDrag(std::uint32_t point, const glm::dvec3& target, bool active);
  // Mouse ray (world frame; direction non-zero, need not be normalised) and button state, as
  // GpuSolver::setPickRay: the frame the button goes down grabs the point nearest the ray among
  // those in front of the origin and within kPickRadius mean edges of the ray (none: nothing is
  // grabbed); while it stays down setDrag pulls that point toward origin + direction * (grab
  // depth); releasing lets go. Ignored unless settings().drag.
  void setPickRay(const glm::dvec3& origin, const glm::dvec3& direction, bool buttonDown);
  std::optional<std::uint32_t> pickedPoint() const { return picked_; }  // setPickRay's grab
  // What the press searches, as GpuSolver::pickAmong: the simulation points (null, the default), or
  // the rendered vertices `map` carries (app::MappedSimulation; mapped from the current positions at
  // the press, in double). The grab then drags the vertex's carrier (mesh::carrier) so that the
  // vertex follows the ray. map must outlive its use here.
  void pickAmong(const mesh::VertexMap* map) { shownMap_ = map; }
  std::optional<std::uint32_t> pickedShown() const { return shown_; }  // the grabbed vertex among those searched
  double pickDepth() const { return pickDepth_; }  // its ray parameter at the grab, m

  // The watchdog's events (a flagged state restored from its last good snapshot or rest) and the
  // last cause; 0 and "" when the watchdog is off.
  std::size_t watchdogEvents() const;
  std::string watchdogCause() const;

  // State, world frame (#N each). setState throws std::invalid_argument on a size mismatch.
  const std::vector<Vec3>& position() const { return position_; }
  const std::vector<Vec3>& velocity() const { return velocity_; }
  void setState(std::vector<Vec3> position, std::vector<Vec3> velocity);
  const std::vector<std::uint8_t>& fixed() const { return fixed_; }  // 1 = fixed point
  // The folded-mesh meter: render tets whose deformed volume is negative (mesh::invertedTets).
  std::size_t invertedTets() const;

  // Energies at the current state, J. elastic = sum_i V_i * strainEnergyDensity_i (incl. the kv term);
  // gravity = -sum_i m_i g . x_i.
  double kineticEnergy() const;
  double elasticEnergy() const;
  double gravityEnergy() const;
  // Internal elastic forces at the current positions (gather form), N, #N.
  std::vector<Vec3> internalForces() const;
  // Per-point fields of the last strain pass (a substep's, or setState's at the state it set; zeros
  // after a reset), #N, the same the GPU solver's readScalar gives: the strain energy density incl.
  // the kv term and the point's share of the stabilisation energy (J/m^3), the von Mises stress of
  // the model's stress (Pa), det F.
  // The stabilisation's share is added when asked for (the substeps' pair form has no energy).
  const std::vector<double>& strainEnergyDensity() const;
  const std::vector<double>& scalar(PointScalar which) const;

 private:
  void rebuild();
  void markFixed();
  void strainPass(const std::vector<Vec3>& x);
  void forcePass(double dt);
  void applyContacts(std::uint32_t p);

  mesh::TetMesh mesh_;
  Settings settings_;
  double stabilizationScale_;  // PointData::stabilizationScale of every precompute
  PointData data_;
  std::unique_ptr<ThreadPool> pool_;
  std::vector<Vec3> position_, velocity_;
  std::vector<Mat3> forceMatrix_;    // G_i of the current substep
  std::vector<double> energyDensity_, vonMises_, detF_;  // per point, the last strain pass's
  std::vector<Real> stretch_;        // per point, largest principal stretch of F (last strain pass)
  std::vector<Real> previousStretch_;  // per point, stretch_ of the strain pass before the last
  std::vector<Mat3> gradient_;       // per point, F of the last strain pass
  std::vector<Vec3> displacement_;   // per point, u = x - X of the last strain pass (the tet term's input)
  mutable std::vector<double> shownEnergy_;  // energyDensity_ plus the stabilisation's share
  mutable bool shownEnergyCurrent_ = false;  // shownEnergy_ is of the last strain pass
  std::vector<Vec3> tetForce_;       // per point, the stabilisation's tet force, N
  std::vector<Vec3> shellPrediction_;  // the shell penalty's per-entry predictions (core::shellPredictions), m
  Real maxStretch_ = 1.0;
  std::vector<Real> pointStiffening_;  // per point, stretchStiffening of stretch_ (last strain pass)
  StiffnessRows rows_;                 // of the precompute and the fixed set (markFixed)
  std::vector<Real> guardPointStiffening_;  // per point, stretchStiffening of sim::guardStretch (last strain pass)
  Real guardStiffening_ = 1.0;         // core::guardStiffening of pointStiffening_
  mutable std::optional<double> planStiffening_;  // stiffening(), once gathered
  std::vector<std::uint8_t> fixed_;
  std::vector<Real> dragWeight_;     // per point, 0 = not dragged
  std::vector<std::uint32_t> dragHood_;  // the dragged point and its neighbours
  Vec3 dragTarget_{0.0};
  std::uint32_t dragPoint_ = 0;
  bool dragActive_ = false;
  std::size_t restarts_ = 0;
  int substepsRun_ = 0;               // substeps of the last step(plan)
  HeldSubsteps held_;                 // the last re-split frame's count at its mean step (sim::kHeldDecay)
  Vec3 dragOffset_{0.0};             // dragCentroid() - x_p when the point was grabbed
  std::optional<std::uint32_t> picked_;  // setPickRay's grab
  std::optional<std::uint32_t> shown_;   // the searched vertex it grabbed (picked_ itself unless mapped)
  double pickDepth_ = 0.0;               // shown_'s distance along the ray at the grab, m
  glm::dvec3 pickOffset_{0.0};           // x_picked - x_shown at the grab, m
  const mesh::VertexMap* shownMap_ = nullptr;  // pickAmong's
  bool buttonDown_ = false;
  std::unique_ptr<StateWatchdog> watchdog_;  // null when off
  mutable RestSpectrum spectrum_;            // the spectral rule's estimate, made on first use
  Vec3 dragCentroid() const;         // sum w_j m_j x_j / sum w_j m_j over the dragged neighbourhood
};

}  // namespace mfem::sim::cpu
