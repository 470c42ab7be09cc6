// The CPU backend's numerical watchdog (sim/cpu/state_watchdog.h) and the rules it shares with the
// GPU one: the runaway speed limit, the cause text, and the restart on a new precompute.
#include "sim/cpu/state_watchdog.h"
#include "sim/core/watchdog_policy.h"

#include "lattice.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>

using namespace mfem::sim;
using namespace mfem::sim::cpu;

namespace {

Settings cantilever() {
  Settings s;
  s.material = {1e5, 0.3, 1000.0, 2.0, 0.0};
  s.fixed = {Box{Vec3(-1.0), Vec3(1.0, 1.0, 0.01)}};
  return s;
}

double maxDistance(const std::vector<Vec3>& a, const std::vector<Vec3>& b) {
  double d = 0.0;
  for (std::size_t i = 0; i < a.size(); ++i) d = std::max(d, glm::length(a[i] - b[i]));
  return d;
}

bool allFinite(const CpuSolver& s) {
  for (std::size_t i = 0; i < s.position().size(); ++i)
    if (!std::isfinite(glm::dot(s.position()[i], s.position()[i]) + glm::dot(s.velocity()[i], s.velocity()[i]))) return false;
  return true;
}

TEST(RunawayRule, SpeedLimitIsTenTimesTheSceneSpeeds) {
  Settings s = cantilever();
  s.gravity = Vec3(0.0, -8.0, 0.0);
  s.dragStiffness = 400.0;
  const double diagonal = 2.0;
  // 10 (c_p + sqrt(2 * 8 * 2) + 20 * 2) = 10 (c_p + 5.657 + 40)
  EXPECT_NEAR(runawaySpeedLimit(s, diagonal), 10.0 * (pWaveSpeed(s.material) + std::sqrt(32.0) + 40.0), 1e-9);
  s.material.E *= 4.0;  // c_p doubles
  EXPECT_GT(runawaySpeedLimit(s, diagonal), runawaySpeedLimit(cantilever(), diagonal));
}

TEST(RunawayRule, CauseNamesWhatWasFound) {
  EXPECT_EQ(describeRunaway(true, false, 3.0), "non-finite position or velocity");
  EXPECT_EQ(describeRunaway(false, true, 12.5), "speed above 12.500000 m/s");
  EXPECT_EQ(describeRunaway(true, true, 1.0), "non-finite position or velocity; speed above 1.000000 m/s");
}

TEST(StateWatchdog, CleanRunHasNoEventsAndLeavesTheStateAlone) {
  CpuSolver solver(mfem::test::beamMesh(), cantilever());
  StateWatchdog watchdog;
  for (int frame = 0; frame < 20; ++frame) {
    solver.step();
    const std::vector<Vec3> before = solver.position();
    EXPECT_FALSE(watchdog.check(solver));
    EXPECT_EQ(maxDistance(before, solver.position()), 0.0);
  }
  EXPECT_EQ(watchdog.events(), 0u);
  EXPECT_EQ(watchdog.lastCause(), "");
}

TEST(StateWatchdog, NanVelocityIsRestoredToTheLastSnapshot) {
  CpuSolver solver(mfem::test::beamMesh(), cantilever());
  StateWatchdog watchdog;
  std::vector<Vec3> snapshot;
  constexpr int kInterval = WatchdogPolicy::kSnapshotInterval;
  for (int frame = 1; frame <= 2 * kInterval + 3; ++frame) {
    solver.step();
    ASSERT_FALSE(watchdog.check(solver));
    if ((frame - 1) % kInterval == 0) snapshot = solver.position();  // checks 1, 9, 17 take one
  }
  std::vector<Vec3> v = solver.velocity();
  v[17].y = std::numeric_limits<double>::quiet_NaN();
  solver.setState(solver.position(), v);
  EXPECT_TRUE(watchdog.check(solver));
  EXPECT_EQ(watchdog.events(), 1u);
  EXPECT_EQ(watchdog.lastCause(), "non-finite position or velocity");
  EXPECT_TRUE(allFinite(solver));
  EXPECT_EQ(maxDistance(solver.position(), snapshot), 0.0) << "restored to the last good snapshot";
  EXPECT_GT(maxDistance(snapshot, solver.pointData().restPosition), 1e-5) << "a deformed snapshot, not rest";
  for (int frame = 0; frame < 5; ++frame) {
    solver.step();
    EXPECT_FALSE(watchdog.check(solver));
    EXPECT_TRUE(allFinite(solver));
  }
  EXPECT_EQ(solver.settings().material.E, cantilever().material.E) << "settings are kept";
  v = solver.velocity();
  v[3].x = std::numeric_limits<double>::infinity();
  solver.setState(solver.position(), v);
  EXPECT_TRUE(watchdog.check(solver));
  EXPECT_EQ(watchdog.events(), 2u);
  EXPECT_EQ(maxDistance(solver.position(), solver.pointData().restPosition), 0.0)
      << "a second flag within the repeat window goes back to rest, not to the same snapshot";
}

TEST(StateWatchdog, SnapshotOfAnotherStartIsNeverRestored) {
  // Snapshots taken before a new precompute (which restarts the solver) belong to the old
  // discretisation: a flag after it restores rest.
  Settings s = cantilever();
  CpuSolver solver(mfem::test::beamMesh(), s);
  StateWatchdog watchdog;
  for (int frame = 0; frame < 3 * WatchdogPolicy::kSnapshotInterval; ++frame) {
    solver.step();
    ASSERT_FALSE(watchdog.check(solver));
  }
  s.support = 2.5;
  solver.setSettings(s);
  solver.step();
  std::vector<Vec3> v = solver.velocity();
  v[17].y = std::numeric_limits<double>::quiet_NaN();
  solver.setState(solver.position(), v);
  EXPECT_TRUE(watchdog.check(solver));
  EXPECT_EQ(maxDistance(solver.position(), solver.pointData().restPosition), 0.0);
}

TEST(StateWatchdog, RunawaySpeedWithoutSnapshotRestoresRest) {
  CpuSolver solver(mfem::test::beamMesh(), cantilever());
  StateWatchdog watchdog;
  std::vector<Vec3> v(solver.position().size(), Vec3(0.0));
  v[5].x = 1.01 * runawaySpeedLimit(solver.settings(), glm::length(Vec3(0.3, 0.3, 1.0)));
  solver.setState(solver.position(), v);
  EXPECT_TRUE(watchdog.check(solver));
  EXPECT_NE(watchdog.lastCause().find("speed above "), std::string::npos) << watchdog.lastCause();
  EXPECT_EQ(maxDistance(solver.position(), solver.pointData().restPosition), 0.0);
  EXPECT_EQ(maxDistance(solver.velocity(), std::vector<Vec3>(v.size(), Vec3(0.0))), 0.0);
  v[5].x *= 0.98 / 1.01;  // just under the limit: not flagged
  solver.setState(solver.position(), v);
  EXPECT_FALSE(watchdog.check(solver));
}

TEST(WatchdogPolicy, SnapshotsEveryIntervalAndEscalatesRepeatsToRest) {
  using R = WatchdogPolicy::Restore;
  WatchdogPolicy p;
  EXPECT_EQ(p.flagged(), R::Rest) << "no snapshot yet";
  for (int i = 0; i < WatchdogPolicy::kRepeatWindow - 1; ++i) p.clean(p.beginCheck());
  EXPECT_TRUE(p.haveGood()) << "candidates at checks 1 and 9 read clean";
  EXPECT_EQ(p.flagged(), R::Rest) << "the first restore was only kRepeatWindow - 1 clean checks ago";
  EXPECT_FALSE(p.haveGood()) << "escalating drops the snapshot";
  int candidates = 0;
  for (int i = 0; i < 3 * WatchdogPolicy::kSnapshotInterval; ++i) {
    const bool c = p.beginCheck();
    candidates += c;
    p.clean(c);
  }
  EXPECT_EQ(candidates, 3);
  EXPECT_EQ(p.flagged(), R::Snapshot) << "kRepeatWindow clean checks since the last restore";
  p.clean(p.beginCheck());
  EXPECT_EQ(p.flagged(), R::Rest) << "flagged again one check after a restore";
  EXPECT_EQ(p.events(), 4u);
  p.forget();
  EXPECT_FALSE(p.haveGood());
  EXPECT_EQ(p.events(), 4u) << "events survive forget()";
  EXPECT_TRUE(p.beginCheck()) << "the first check after forget() takes a candidate";
}

TEST(CpuSolver, NewPrecomputeRestartsFromRest) {
  Settings s = cantilever();
  CpuSolver solver(mfem::test::beamMesh(), s);
  for (int frame = 0; frame < 10; ++frame) solver.step();
  ASSERT_GT(maxDistance(solver.position(), solver.pointData().restPosition), 1e-4);
  s.material.E *= 2.0;  // no precompute: the state is kept
  const std::vector<Vec3> before = solver.position();
  solver.setSettings(s);
  EXPECT_EQ(maxDistance(solver.position(), before), 0.0);
  s.support = 2.5;  // a new precompute
  ASSERT_TRUE(needsPrecompute(solver.settings(), s));
  solver.setSettings(s);
  EXPECT_EQ(maxDistance(solver.position(), solver.pointData().restPosition), 0.0);
  EXPECT_EQ(maxDistance(solver.velocity(), std::vector<Vec3>(before.size(), Vec3(0.0))), 0.0);
  EXPECT_NEAR(solver.maxStretch(), 1.0, 1e-9);  // re-measured at rest: I up to the MLS sum's rounding
}

}  // namespace

TEST(StateWatchdog, SolverOwnsItsWatchdogWhenAskedTo) {
  // CpuSolver(..., watchdog = true) checks at the end of every step(), as GpuSolver::step() does; a
  // reference solver (the default) shows the blow-up instead.
  const double nan = std::numeric_limits<double>::quiet_NaN();
  for (const bool on : {true, false}) {
    CpuSolver solver(mfem::test::beamMesh(), cantilever(), 1, on);
    for (int frame = 0; frame < 10; ++frame) solver.step();
    std::vector<Vec3> v = solver.velocity();
    v.back() = Vec3(nan);  // a free point (the clamped ones are reset to rest every substep)
    solver.setState(solver.position(), v);
    solver.step();
    EXPECT_EQ(allFinite(solver), on);
    EXPECT_EQ(solver.watchdogEvents(), on ? 1u : 0u);
    EXPECT_EQ(solver.watchdogCause(), on ? "non-finite position or velocity" : "");
  }
}
