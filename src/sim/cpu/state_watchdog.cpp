#include "sim/cpu/state_watchdog.h"

#include <algorithm>
#include <cmath>

namespace mfem::sim::cpu {
namespace {

double restDiagonal(const PointData& data) {
  Vec3 lo(INFINITY), hi(-INFINITY);
  for (const Vec3& x : data.restPosition) lo = glm::min(lo, x), hi = glm::max(hi, x);
  return glm::length(hi - lo);
}

}  // namespace

bool StateWatchdog::check(CpuSolver& solver) {
  const double limit = runawaySpeedLimit(solver.settings(), restDiagonal(solver.pointData()));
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
  }
  return true;
}

void StateWatchdog::forget() { policy_.forget(); }

}  // namespace mfem::sim::cpu
