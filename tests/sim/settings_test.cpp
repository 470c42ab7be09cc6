// Tests of src/sim/core/settings.cpp and step_policy.cpp: Lamé parameters, the P-wave speed (with kv) and the substep rule.
#include "sim/core/settings.h"
#include "sim/core/step_policy.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <stdexcept>

using namespace mfem::sim;

TEST(Settings, PWaveModulusAddsKvToTheBulkModulus) {
  Material m;
  m.E = 3e4;
  m.nu = 0.45;
  m.kv = 0.0;
  const double withoutKv = pWaveModulus(m);
  constexpr double kRelative = 1e-12;  // closed forms in double, a few roundings
  EXPECT_NEAR(withoutKv, lameLambda(m) + 2.0 * lameMu(m), kRelative * withoutKv);
  m.kv = 1e7;
  EXPECT_NEAR(pWaveModulus(m), withoutKv + 1e7, kRelative * pWaveModulus(m));
  EXPECT_NEAR(pWaveSpeed(m), std::sqrt((withoutKv + 1e7) / m.density), kRelative * pWaveSpeed(m));
}

TEST(Settings, GeometricStableDtShrinksWithKv) {
  Settings s;
  s.substepRule = SubstepRule::Geometric;
  s.material.E = 3e4;
  const StabilityScale a{2e-3, 0.0};  // m, a liver-like spacing
  const double soft = stableDt(s, a);
  constexpr double kRelative = 1e-12;  // the same closed form, a few roundings
  EXPECT_NEAR(soft, s.cflSafety * a.minSpacing / pWaveSpeed(s.material), kRelative * soft);
  s.material.kv = 1e7;  // the kv slider's top: ~90x the P-wave modulus of E = 3e4 Pa, nu = 0.45
  const double stiff = stableDt(s, a);
  constexpr double kFactor = 9.0;  // sqrt((1.14e5 + 1e7) / 1.14e5) = 9.4
  EXPECT_LT(stiff * kFactor, soft);
  EXPECT_EQ(substepsPerFrame(s, a), int(std::ceil(s.dt / stiff)));
}

TEST(Settings, ManualSubstepsWinAndAutoIsAtLeastOne) {
  Settings s;
  s.substeps = 7;
  EXPECT_EQ(substepsPerFrame(s, {1e-3, 1e8}), 7);
  s.substeps = 0;
  EXPECT_EQ(substepsPerFrame(s, {10.0, 1.0}), 1);  // omega = 1 rad/s: one substep is stable
}

TEST(Settings, SpectralStableDtIsTheDampedLeapFrogLimit) {
  Settings s;
  s.material.damping = 0.0;
  s.spectralSafety = 1.0;
  const StabilityScale scale{0.0, 1e6};  // omega_max = 1000 rad/s
  constexpr double kRelative = 1e-12;    // closed forms, a few roundings
  EXPECT_NEAR(stableDt(s, scale), 2e-3, kRelative);  // 2 / omega
  // With damping c the step v += dt (-omega^2 x - c v), x += dt v is stable while
  // dt^2 omega^2 < 4 - 2 c dt: at the returned dt both sides are equal.
  s.material.damping = 300.0;
  const double dt = stableDt(s, scale);
  EXPECT_NEAR(dt * dt * 1e6, 4.0 - 2.0 * 300.0 * dt, kRelative * 4.0);
  EXPECT_LT(dt, 2e-3);
  // The stretch stiffens omega^2; the drag spring adds its stiffness; the safety factor scales dt.
  s.material.damping = 0.0;
  EXPECT_NEAR(stableDt(s, scale, 2.0), 2.0 / std::sqrt(1e6 * stretchStiffening(s.material, 2.0)), kRelative);
  s.drag = true;
  s.dragStiffness = 3e6;
  EXPECT_NEAR(stableDt(s, scale), 1e-3, kRelative);  // omega^2 = 4e6
  s.spectralSafety = 0.5;
  EXPECT_NEAR(stableDt(s, scale), 0.5e-3, kRelative);
}

TEST(Settings, NonFiniteStretchIsRefusedNotCounted) {
  const Settings s;
  EXPECT_THROW(substepsPerFrame(s, {1e-3, 1e6}, std::numeric_limits<double>::quiet_NaN()), std::runtime_error);
  EXPECT_THROW(substepsPerFrame(s, {1e-3, 1e6}, std::numeric_limits<double>::infinity()), std::runtime_error);
}

TEST(Settings, StretchShortensTheStableSubstep) {
  Settings s;
  EXPECT_EQ(stretchStiffening(s.material, 1.0), 1.0);
  EXPECT_EQ(stretchStiffening(s.material, 0.5), 1.0);  // compression: the rest modulus bounds it
  constexpr double kExact = 1e-12;                      // 2.5 * 4 - 1.5 in double
  EXPECT_NEAR(stretchStiffening(s.material, 2.0), 8.5, kExact);
  s.material.kv = 1e12;  // the volume term dominates: its bound 2 s^4 - s takes over
  EXPECT_NEAR(stretchStiffening(s.material, 2.0), 30.0, 1e-4);
  s.material.kv = 0.0;
  for (const SubstepRule rule : {SubstepRule::Geometric, SubstepRule::Spectral}) {
    s.substepRule = rule;
    s.material.damping = 0.0;  // the spectral rule's damped limit is not a pure 1/omega scaling
    const StabilityScale scale{1e-3, 1e8};
    EXPECT_NEAR(stableDt(s, scale, 2.0), stableDt(s, scale) / std::sqrt(8.5), kExact * stableDt(s, scale));
    EXPECT_GT(substepsPerFrame(s, scale, 2.0), substepsPerFrame(s, scale));
  }
}

TEST(Settings, StretchStiffeningPerModel) {
  // 1 at rest for every model, growing with stretch; the cof F (x) cof F of the J terms makes the
  // neo-Hookean and corotated bounds grow like s^4 (a uniform dilatation really stiffens them so:
  // dP/ds = lambda (5 s^4 - 2 s) for corotated, against StVK's 1.5 lambda (3 s^2 - 1)).
  Settings s;
  for (MaterialModel m : {MaterialModel::StVK, MaterialModel::NeoHookean, MaterialModel::Corotated}) {
    s.material.model = m;
    EXPECT_EQ(stretchStiffening(s.material, 1.0), 1.0);
    EXPECT_GT(stretchStiffening(s.material, 1.2), 1.0);
    EXPECT_GT(stretchStiffening(s.material, 2.0), stretchStiffening(s.material, 1.2));
  }
  s.material.model = MaterialModel::StVK;
  EXPECT_NEAR(stretchStiffening(s.material, 2.0), 8.5, 1e-12);  // unchanged by the other models
  Settings before, after;
  after.material.model = MaterialModel::NeoHookean;
  EXPECT_FALSE(needsRestart(before, after));  // a model switch keeps the state
  EXPECT_FALSE(needsPrecompute(before, after));
}

TEST(Settings, PlanWithoutACapRunsTheExactCount) {
  Settings s;
  const SubstepPlan plan = planSubsteps(s, 241, 0);
  EXPECT_EQ(plan.count, 241);
  EXPECT_EQ(plan.required, 241);
  EXPECT_DOUBLE_EQ(plan.dt, s.dt / 241);
  EXPECT_DOUBLE_EQ(plan.simulatedFraction(), 1.0);
  EXPECT_EQ(planSubsteps(s, 241, 2000).count, 241);  // a cap above the need changes nothing
  EXPECT_EQ(planSubsteps(s, 0, 0).count, 1);         // at least one substep
}

TEST(Settings, CappedPlanKeepsTheStableSubstepAndRunsSlowMotion) {
  Settings s;
  s.substepRule = SubstepRule::Geometric;
  s.material.E = 1e10;  // the E slider's top: ~1e4 substeps per frame on a liver-like spacing
  const StabilityScale a{2.4e-3, 0.0};
  const int required = substepsPerFrame(s, a);
  ASSERT_GT(required, 2000);
  const SubstepPlan plan = planSubsteps(s, required, 2000);
  EXPECT_EQ(plan.count, 2000);
  EXPECT_EQ(plan.required, required);
  EXPECT_LE(plan.dt, stableDt(s, a)) << "the substep must stay within the CFL limit";
  EXPECT_DOUBLE_EQ(plan.dt, s.dt / required);
  EXPECT_DOUBLE_EQ(plan.simulatedFraction(), 2000.0 / required);
  constexpr double kRounding = 1e-12;  // count * dt against the fraction of the frame dt
  EXPECT_NEAR(plan.count * plan.dt, plan.simulatedFraction() * s.dt, kRounding * s.dt);
}

TEST(Settings, InFrameGuardGathersTheRowsOnlyWhereTheFrameKeepsRealTime) {
  // A frame past its cap already runs in slow motion: its guard keeps the per-point bound
  // (StepPolicy::gathersRows; docs/DESIGN.md section 2). Without a cap, or below it, the rows.
  Settings s;
  EXPECT_TRUE(StepPolicy::gathersRows(planSubsteps(s, 241, 0)));
  EXPECT_TRUE(StepPolicy::gathersRows(planSubsteps(s, 241, 241)));
  EXPECT_FALSE(StepPolicy::gathersRows(planSubsteps(s, 242, 241)));
}

TEST(Settings, InFrameStiffeningLimitInvertsTheInFrameStep) {
  // The stiffening at which sim::inFrameStableDt equals dt, with and without damping and drag, so
  // that the GPU's STRAIN asks for the rows exactly where the CPU's re-split would gather them.
  Settings s;
  const StabilityScale scale{1e-3, 4.0e6};
  for (double damping : {0.0, 2.0, 40.0})
    for (bool drag : {false, true}) {
      s.material.damping = damping;
      s.drag = drag;
      for (double stiffening : {1.0, 2.5, 40.0}) {
        const double dt = inFrameStableDt(s, scale, stiffening);
        EXPECT_NEAR(inFrameStiffeningLimit(s, scale, dt), stiffening, 1e-9 * stiffening)
            << "damping " << damping << " drag " << drag;
      }
    }
}
