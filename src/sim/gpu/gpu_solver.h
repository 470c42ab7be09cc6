#pragma once
// GpuSolver: the meshless FEM step of docs/DESIGN.md sections 2-3 on the GPU in float32, as two
// transform-feedback vertex passes per substep (STRAIN -> FORCE, then swap ping/pong; three with the
// tet stabilisation on: STRAIN -> STABILIZE -> FORCE, stabilization.h), with GPU
// picking and a stall-free numerical watchdog. Same precompute (core::initPointData), same forces,
// same order of operations as cpu::CpuSolver, whose method names it shares.
//
// Needs a current OpenGL 4.5 core context for its whole life (construction, every call,
// destruction). step() and substep() issue GL commands only: no readback, no wait. The read*()
// functions are readbacks (they stall the pipeline): for tests and --export only, never per frame.
//
// Buffers for the renderer / app (float32, tightly packed; read them through texture buffers):
//   positionBuffer(): #N x vec4 (x, y, z world m, w = 0), the current state (read set). It is a
//     different buffer object after each substep (ping-pong): fetch it (or positionTexture(), an
//     RGBA32F view) again after every step().
//   forceMatrixBuffer(): #N x 3 x vec4, 48 bytes per point, texel 3i+c = (column c of G_i (N m),
//     scalar_c), with the per-point scalars of the last substep's STRAIN pass (at the positions
//     before that substep's FORCE): texel 3i+0 .w = strain energy density (J/m^3),
//     texel 3i+1 .w = von Mises of the model's stress (Pa), texel 3i+2 .w = det F (1). With the tet
//     stabilisation on it holds STABILIZE's G' = G + k/4 sum VD_t, and the energy density includes
//     the point's share of the stabilisation energy (as CpuSolver::strainEnergyDensity) once
//     scalarView(PointScalar::StrainEnergy) or readScalar has been asked for it. RGBA32F view:
//     forceMatrixTexture(). The same buffer object for the solver's whole life. After reset() it
//     holds zeros until the next substep.
#include "gl/handles.h"
#include "gl/strided_floats.h"
#include "mesh/tet_mesh.h"
#include "sim/core/precompute.h"
#include "sim/core/rest_spectrum.h"
#include "sim/gpu/passes.h"
#include "sim/gpu/picker.h"
#include "sim/gpu/stabilization.h"
#include "sim/gpu/static_data.h"
#include "sim/gpu/substep_clock.h"
#include "sim/gpu/watchdog.h"
#include "sim/core/settings.h"
#include "sim/core/step_policy.h"

#include <cstddef>
#include <cstdint>
#include <memory>
#include <optional>
#include <string>
#include <vector>

namespace mfem::sim::gpu {

class GpuSolver {
 public:
  // Throws std::invalid_argument for invalid settings (validateSettings) or a bad fixed index,
  // gl::ShaderError when a pass does not build. stabilizationScale: as CpuSolver's.
  GpuSolver(mesh::TetMesh mesh, Settings settings, double stabilizationScale = 1.0);
  GpuSolver(const GpuSolver&) = delete;
  GpuSolver& operator=(const GpuSolver&) = delete;

  // Kernel or support changes redo the precompute and upload and restart from rest (reset(); see
  // sim::needsPrecompute), a new material.stabilization restarts from rest (sim::needsRestart); a changed variant (kernel, floor, sphere, drag, any fixed points)
  // rebuilds FORCE; density / fixed sets update the static data. Otherwise positions and
  // velocities are kept.
  void setSettings(const Settings& settings);
  const Settings& settings() const { return settings_; }
  const core::PointData& pointData() const { return data_; }
  std::size_t size() const { return data_.size(); }

  // One frame: the watchdog's signalled check (maybe a restore), the pick passes when the button
  // went down, substepsPerFrame() substeps of dt / n, then the next watchdog check.
  // Under the automatic rule (settings().substeps == 0) each substep's dt is the substep clock's
  // (substep_clock.h): min(plan dt, sim::stableDt at the stretch its own STRAIN measured), so a
  // body that stiffens within the frame runs shorter substeps (the frame then simulates less than
  // its time) instead of an unstable one. Manual counts run plan.dt as planned, as on the CPU.
  // When a clean check shows that the clock shortened a frame's substeps (lastSimulatedFraction()
  // below 1), the next frames plan at least that frame's count over its fraction (relaxing by sim::kHeldDecay a frame),
  // as the CPU solver holds a re-split's step (GpuSolver.ShortenedFrameIsHeldAcrossFrames).
  void step();
  void step(const Settings& settings);  // setSettings(settings) then step()
  void step(const SubstepPlan& plan);   // as step(), with plan.count substeps of at most plan.dt
  // The frame's plan under a cap on substeps (<= 0: none), sim::planSubsteps of substepsPerFrame().
  SubstepPlan substepPlan(int maxSubsteps = 0) const;
  void substep(double dt);              // STRAIN, FORCE, swap; dt > 0 s (throws otherwise); no clock
  void reset();                         // rest positions, zero velocity, drag released

  // sim::stableDtAt / sim::substepsPerFrameAt with stiffening(), as CpuSolver's rule. The
  // stiffening comes from the watchdog's last clean check (its fifth status word, read only once
  // signalled): a frame or two old where the CPU solver's is one substep old, and 1 after a reset,
  // a restore or a new precompute until the next check arrives. Within a frame the substep clock
  // guards against a state that stiffens faster than that (substep_clock.h).
  double stableDt() const;      // sim::stableDtAt of stabilityScale() and stiffening(), s
  // As CpuSolver::stabilityScale: the same estimate, made on the CPU from the same precompute (no
  // GPU readback), so both backends count the same substeps for the same state.
  StabilityScale stabilityScale() const;
  // The step policy (sim/core/step_policy.h) of settings() and this discretisation.
  StepPolicy policy() const;
  double maxStretch() const;    // largest principal stretch of the last checked state (1 = rest)
  double stiffening() const;    // core::rowStiffening of the last checked state (1 = rest)
  // The folded-mesh meter of the last clean watchdog check (render tets with negative deformed
  // volume, counted on the GPU; a frame or two old, nothing before the first check arrives).
  std::optional<std::size_t> invertedTets() const;
  int substepsPerFrame() const; // settings().substeps when > 0, else max(1, ceil(dt / stableDt()))
  // Of the last checked frame (a frame or two old, as maxStretch()): the fraction of its planned time
  // plan.count * plan.dt that it simulated, < 1 when the substep clock shortened its substeps; 1
  // before the first check and after a reset or a restore.
  double lastSimulatedFraction() const { return watchdog_->simulatedFraction(); }

  // Mouse ray (world frame; direction need not be normalised, must be non-zero) and button state.
  // On the frame the button goes down the GPU picks the point nearest the ray (none when it lies
  // farther than kPickRadius mean edges from it, as on the CPU); while it stays down
  // FORCE pulls that point and its neighbours towards origin + direction * (pick depth). Ignored
  // unless settings().drag. Only the ray and the state go to the GPU.
  void setPickRay(const glm::dvec3& origin, const glm::dvec3& direction, bool buttonDown);
  // What the pick searches: the simulation points (positions null, the default), or vertices the
  // user sees that simulation points carry (src/app/mapped_simulation.h): #count positions (vec4
  // texture buffer, current when the button goes down) and the point carrying each (R32UI texture
  // buffer). The grab then drags the carrier so that the shown vertex follows the ray. The textures
  // must outlive their use here.
  struct ShownVertices {
    const gl::Texture* positions = nullptr;
    GLsizei count = 0;
    const gl::Texture* carrier = nullptr;
  };
  void pickAmong(const ShownVertices& shown) { shown_ = shown; }
  // CpuSolver's form (tests): drag `point` towards `target`. Throws std::out_of_range.
  void setDrag(std::uint32_t point, const glm::dvec3& target, bool active);

  // Waits for the watchdog's check in flight, then checks the current state and waits for that too,
  // restoring it when flagged: afterwards the state is the one the watchdog accepted (or restored)
  // and watchdogEvents() includes this frame. A stall (two fence waits): summaries only.
  void settleWatchdog();
  // Watchdog events (a flagged state restored from the last good snapshot or rest).
  std::size_t watchdogEvents() const { return watchdog_->events(); }
  const std::string& watchdogCause() const { return watchdog_->lastCause(); }
  float speedLimit() const { return watchdog_->speedLimit(); }  // m/s, derived from the scene

  const gl::Buffer& positionBuffer() const { return ping_.position; }
  const gl::Texture& positionTexture() const { return ping_.positionView; }
  const gl::Buffer& velocityBuffer() const { return ping_.velocity; }
  const gl::Buffer& forceMatrixBuffer() const { return G_.storage.buffer; }
  const gl::Texture& forceMatrixTexture() const { return G_.storage.view; }
  // Where `which` of every point sits in forceMatrixBuffer() (the layout above): for the renderer.
  // For the strain energy under the tet stabilisation the first call after a substep adds each
  // point's share of the stabilisation energy first (Stabilization::addEnergy: two passes, GL
  // commands only), which the substeps' pair form leaves out.
  gl::StridedFloats scalarView(PointScalar which) const;
  const gl::Buffer& pickRecordBuffer() const { return picker_->record(); }  // see picker.h
  // Bytes of GPU buffer storage the solver owns (state, G, static data, pick, watchdog), total.
  std::size_t gpuBytes() const;
  // Bytes one substep moves (STRAIN + FORCE, no drag), every texel fetch and captured output counted
  // once, caches ignored: per point 104 (STRAIN: x_i, offsets, X_i, d_i and V_i, G_i written) + 168
  // (FORCE: x, v, X and m, h and fixed, d_i, G_p, offsets, x and v written); per pair 48 (STRAIN: the
  // pair texel, x_j, X_j) + 64 (FORCE: the reverse pair texel, G_k). Stabilised, also per point 216
  // (STRAIN: F written 48; STABILIZE: offsets 8, G 48, x_p and X_p 32, G' and h written 64; FORCE: h
  // 16) and per tet pair 116 (STABILIZE: q 4, (a, w) and (c, b) 32, x_q and X_q 32, F_q 48). Divided
  // by the device's bandwidth it is the floor under a substep's time.
  std::size_t bytesPerSubstep() const;

  // Readbacks (stall; tests and export only). #N each, world frame.
  std::vector<glm::dvec3> readPositions() const;
  std::vector<glm::dvec3> readVelocities() const;
  std::vector<glm::dmat3> readForceMatrices() const;  // G_i of the last substep (G' when stabilised)
  std::vector<double> readStrainEnergyDensity() const;  // J/m^3
  std::vector<double> readVonMises() const;             // Pa
  std::vector<double> readScalar(PointScalar which) const;  // the last STRAIN pass's, #N (as scalarView)
  std::uint32_t readPickedPoint() const;  // layout::kPickNone when nothing is picked
  // Upload a state (tests); throws std::invalid_argument on a size mismatch.
  void setState(const std::vector<glm::dvec3>& position, const std::vector<glm::dvec3>& velocity);
  // Test hook: fills G and the write set with NaN, so a test can check that a pass wrote everything.
  void poisonOutputs() const;
  // Test hook: where the shell penalty's fits run (stabilization.h; default Auto). Rebuilds the
  // stabilisation's passes; the state is kept.
  void setShellFit(ShellFit fit);
  bool shellFitInStrain() const { return stabilization_ && stabilization_->shellFitInStrain(); }

 private:
  void rebuild();
  void rebuildForcePass();
  void updateStabilization();  // makes or drops stabilization_ and picks STRAIN's variant to match
  void runSubstep(double dt, const SubstepClock* clock);  // substep(); clock: dt is the clock's instead
  void addStabilizationEnergy() const;  // Stabilization::addEnergy once after a substep, if stabilised
  void updateHeldCount();               // after poll: a new clean check of a shortened frame holds its count
  float deriveSpeedLimit() const;
  DragInput dragInput() const;
  mutable core::RestSpectrum spectrum_;  // the spectral rule's estimate, made on first use

  mesh::TetMesh mesh_;
  Settings settings_;
  double stabilizationScale_;  // core::PointData::stabilizationScale of every precompute
  core::PointData data_;
  std::vector<std::uint8_t> fixed_;
  StaticData static_;
  PointState ping_, pong_;  // ping = read set, pong = write set
  ForceMatrices G_;
  std::unique_ptr<StrainPass> strain_;
  std::unique_ptr<Stabilization> stabilization_;  // only while core::stabilizationModulus > 0
  ShellFit shellFit_ = ShellFit::Auto;
  std::unique_ptr<ForcePass> force_;
  std::unique_ptr<Picker> picker_;
  std::unique_ptr<Watchdog> watchdog_;
  std::unique_ptr<SubstepClock> clock_;
  glm::vec3 rayOrigin_{0.0f}, rayDirection_{0.0f, 0.0f, -1.0f};
  bool buttonDown_ = false, pickPending_ = false, dragActive_ = false;
  std::uint32_t dragPoint_ = 0;  // setDrag's point (a new one is a new grab)
  ShownVertices shown_;          // pickAmong's
  // A substep ran since the last reset, setState or addStabilizationEnergy: G's energy density
  // lacks the stabilisation's share, and pong_ and STRAIN's F are still that substep's strain state.
  mutable bool energyPending_ = false;
  // The count a shortened frame needed (sim::kHeldDecay); the clocked count of the last frame and
  // of the frame whose check is in flight; the clean checks already seen.
  HeldSubsteps held_;
  int checkedCount_ = 0, frameCount_ = 0;
  std::size_t seenChecks_ = 0;
};

}  // namespace mfem::sim::gpu
