#pragma once
// Numerical watchdog of the GPU state, with no stalls: once per frame (when the previous check has
// been read) a compute pass ORs status bits into a GPU word (non-finite x or v; a speed above the
// limit), atomicMax-es the largest principal stretch (float bits) into a second and writes every
// point's stretchStiffening, a second pass (row_stiffening.comp) gathers those into the substep
// rule's stiffening (core::rowStiffening, a fifth word), a third (inverted.comp) counts the render
// tets with negative deformed volume into a third word (the folded-mesh meter), a fourth word is
// copied from the substep clock (the simulated fraction of the frame); the words (StatusWords in records.h) come back through a gl::StatusReadback (a
// persistently mapped staging buffer behind a fence): poll() reads them only once the fence has
// signalled, never waits. Every WatchdogPolicy::kSnapshotInterval checks, the checked state itself
// is copied GPU-to-GPU into a candidate snapshot; when that check reads clean, the candidate
// becomes the last good snapshot. A flagged check restores the last good snapshot or the rest state
// (sim::WatchdogPolicy, shared with the CPU backend's watchdog: a second flag soon after a restore
// goes back to rest).
#include "gl/handles.h"
#include "gl/status_readback.h"
#include "sim/gpu/passes.h"
#include "sim/core/step_policy.h"
#include "sim/core/watchdog_policy.h"

#include <cstddef>
#include <cstdint>
#include <optional>
#include <string>

namespace mfem::sim::gpu {

class Watchdog {
 public:
  // count points, tets render tets; speedLimit in m/s (> 0). Throws gl::ShaderError.
  Watchdog(std::size_t count, std::size_t tets, float speedLimit);
  // The material the per-point stiffening is measured with (sim::stiffeningMaterial).
  void setMaterial(const StiffeningMaterial& material) { material_ = material; }
  Watchdog(const Watchdog&) = delete;
  Watchdog& operator=(const Watchdog&) = delete;

  // Issues a check of `state` unless one is still in flight (data: its neighbour lists, for F, and
  // its tet corners, for the meter). clock: the substep clock's buffer (substep_clock.h), whose
  // simulated fraction of the frame just run is copied with the status words; null: 1. Returns
  // whether it issued one (false while the last is in flight).
  bool check(const PointState& state, const StaticData& data, const gl::Buffer* clock = nullptr);
  // Reads a signalled check; on a flagged one copies the last good snapshot (or `rest` positions and
  // zero velocities) into `state` and returns true. Returns false when clean or not yet signalled.
  // wait = true blocks until the check in flight has signalled (a stall: for summaries only).
  bool poll(const PointState& state, const gl::Buffer& rest, bool wait = false);
  void forget();  // drops the in-flight check and the snapshots (after reset or a new mesh)

  void setSpeedLimit(float speedLimit) { speedLimit_ = speedLimit; }
  float speedLimit() const { return speedLimit_; }
  std::size_t events() const { return policy_.events(); }
  const std::string& lastCause() const { return lastCause_; }  // "" before the first event
  // Largest principal stretch of any point's F in the last clean check (1 before any, after
  // forget() and after a restore): the GPU solver's substep rule reads it, as the CPU one reads its
  // own strain pass's. A frame or two old, like every status word.
  float measuredStretch() const { return measuredStretch_; }
  // The substep rule's stiffening of the last clean check (core::rowStiffening; 1 before any, after
  // forget() and after a restore), which the GPU solver's plan reads. A frame or two old.
  float measuredStiffening() const { return measuredStiffening_; }
  // The folded-mesh meter of the last clean check: render tets with negative deformed volume
  // (nothing before the first, after forget() and after a restore).
  std::optional<std::size_t> invertedTets() const { return invertedTets_; }
  // Of the last clean check: the fraction of its frame's planned time (plan.count * plan.dt) the
  // substep clock let it simulate, in (0, 1]; 1 before any check, after forget() and a restore.
  float simulatedFraction() const { return simulatedFraction_; }
  // How many clean checks have been read (so a caller sees each one's values once).
  std::size_t cleanChecks() const { return cleanChecks_; }
  std::size_t bytes() const;  // GPU storage it owns: status words, staging, the four snapshot buffers

 private:
  void restore(const PointState& state, const gl::Buffer& rest, WatchdogPolicy::Restore what) const;
  std::size_t count_;
  float speedLimit_;
  std::size_t tets_;
  gl::Program program_, inverted_, rows_;
  GLint countLocation_, speedLimitLocation_, tetCountLocation_, rowCountLocation_;
  GLint lambdaLocation_, muLocation_, kvLocation_, modelLocation_;
  StiffeningMaterial material_;
  gl::Buffer status_, pointStiffening_;
  gl::StatusReadback readback_;
  bool candidateInFlight_ = false;
  WatchdogPolicy policy_;
  gl::Buffer candidatePosition_, candidateVelocity_, goodPosition_, goodVelocity_;
  std::string lastCause_;
  float measuredStretch_ = 1.0f;
  float measuredStiffening_ = 1.0f;
  float simulatedFraction_ = 1.0f;
  std::size_t cleanChecks_ = 0;
  std::optional<std::size_t> invertedTets_;
};

// Human-readable cause of a status word ("non-finite position or velocity", "speed above 12 m/s").
std::string describeStatus(std::uint32_t status, float speedLimit);

}  // namespace mfem::sim::gpu
