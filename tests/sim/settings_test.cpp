// Tests of src/sim/settings.cpp: Lamé parameters, the P-wave speed (with kv) and the substep rule.
#include "sim/settings.h"

#include <gtest/gtest.h>

#include <cmath>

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

TEST(Settings, StableDtShrinksWithKv) {
  Settings s;
  s.material.E = 3e4;
  const double a = 2e-3;  // m, a liver-like spacing
  const double soft = stableDt(s, a);
  constexpr double kRelative = 1e-12;  // the same closed form, a few roundings
  EXPECT_NEAR(soft, s.cflSafety * a / pWaveSpeed(s.material), kRelative * soft);
  s.material.kv = 1e7;  // the kv slider's top: ~90x the P-wave modulus of E = 3e4 Pa, nu = 0.45
  const double stiff = stableDt(s, a);
  constexpr double kFactor = 9.0;  // sqrt((1.14e5 + 1e7) / 1.14e5) = 9.4
  EXPECT_LT(stiff * kFactor, soft);
  EXPECT_EQ(substepsPerFrame(s, a), int(std::ceil(s.dt / stiff)));
}

TEST(Settings, ManualSubstepsWinAndAutoIsAtLeastOne) {
  Settings s;
  s.substeps = 7;
  EXPECT_EQ(substepsPerFrame(s, 1e-3), 7);
  s.substeps = 0;
  s.material.E = 1e2;
  EXPECT_EQ(substepsPerFrame(s, 10.0), 1);  // a huge spacing: one substep is stable
}

TEST(Settings, StretchShortensTheStableSubstep) {
  EXPECT_EQ(stretchStiffening(1.0), 1.0);
  EXPECT_EQ(stretchStiffening(0.5), 1.0);  // compression: the rest modulus bounds it
  constexpr double kExact = 1e-12;          // (3 * 4 - 1) / 2 in double
  EXPECT_NEAR(stretchStiffening(2.0), 5.5, kExact);
  Settings s;
  EXPECT_NEAR(stableDt(s, 1e-3, 2.0), stableDt(s, 1e-3) / std::sqrt(5.5), kExact * stableDt(s, 1e-3));
  EXPECT_GT(substepsPerFrame(s, 1e-3, 2.0), substepsPerFrame(s, 1e-3));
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
  s.material.E = 1e10;  // the E slider's top: ~1e4 substeps per frame on a liver-like spacing
  const double a = 2.4e-3;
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
