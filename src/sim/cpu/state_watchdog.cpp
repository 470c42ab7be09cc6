#include "sim/cpu/state_watchdog.h"

#include <cmath>

namespace mfem::sim::cpu {

bool StateWatchdog::check(CpuSolver& solver) {
  if (solver.restarts() != restarts_) {
    policy_.forget();
    restarts_ = solver.restarts();
  }
  const double limit = runawaySpeedLimit(solver.settings(), solver.pointData().restDiagonal);
  const auto& x = solver.position();
  const auto& v = solver.velocity();
  bool nonFinite = false, tooFast = false;
  for (std::size_t i = 0; i < x.size(); ++i) {
    if (!std::isfinite(x[i].x + x[i].y + x[i].z + v[i].x + v[i].y + v[i].z)) nonFinite = true;
    else if (glm::dot(v[i], v[i]) > limit * limit) tooFast = true;
  }
  const bool candidate = policy_.beginCheck();
  if (!nonFinite && !tooFast) {
    if (candidate) goodPosition_ = x, goodVelocity_ = v;  // checked already: good at once
    policy_.clean(candidate);
    return false;
  }
  lastCause_ = describeRunaway(nonFinite, tooFast, limit);
  if (policy_.flagged() == WatchdogPolicy::Restore::Snapshot) {
    solver.setState(goodPosition_, goodVelocity_);
  } else {
    solver.reset();
    restarts_ = solver.restarts();  // its own restart: keep the policy's repeat window
  }
  return true;
}

}  // namespace mfem::sim::cpu
