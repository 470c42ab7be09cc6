#pragma once
// The CPU backend's numerical watchdog: the GPU watchdog's rule and behaviour (sim/gpu/watchdog.h)
// on host memory. check() after each frame flags a non-finite position or velocity, or a speed above
// sim::runawaySpeedLimit; a flagged check restores the last good snapshot or the rest state
// (sim::WatchdogPolicy decides, as on the GPU) and records the cause. Settings are never touched:
// the user changes what caused it.
#include "sim/cpu/cpu_solver.h"
#include "sim/core/watchdog_policy.h"

#include <cstddef>
#include <string>
#include <vector>

namespace mfem::sim::cpu {

class StateWatchdog {
 public:
  // Checks the solver's state; on a flagged one restores it and returns true. A restart of the
  // solver since the last check (CpuSolver::restarts(): reset or a new precompute) drops the
  // snapshot first, as the GPU solver's reset() does for its watchdog.
  bool check(CpuSolver& solver);

  std::size_t events() const { return policy_.events(); }
  const std::string& lastCause() const { return lastCause_; }  // "" before the first event

 private:
  WatchdogPolicy policy_;
  std::size_t restarts_ = 0;  // the solver's restarts() the snapshot belongs to
  std::vector<Vec3> goodPosition_, goodVelocity_;
  std::string lastCause_;
};

}  // namespace mfem::sim::cpu
