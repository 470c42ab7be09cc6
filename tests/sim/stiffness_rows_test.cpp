// core::stiffnessRows / rowStiffening / guardStiffening (src/sim/core/stiffness_rows.h): the substep
// rule's per-point share of the spectrum. 1 at rest, the model's stiffening for a body stretched alike
// everywhere, less than the worst point's for one stretched point, the guard never below the plan,
// a blown-up point non-finite; and the CPU solver's rule through them.
#include "sim/core/stiffness_rows.h"

#include "sim/core/rest_spectrum.h"
#include "sim/core/step_policy.h"
#include "sim/cpu/cpu_solver.h"
#include "lattice.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>

using namespace mfem::sim;
using namespace mfem::sim::core;

namespace {

Settings cantilever() {  // the beam clamped at z = 0
  Settings s;
  s.material.E = 1.0e6;
  s.material.nu = 0.3;
  s.fixed.push_back({{-1.0, -1.0, -1.0}, {1.0, 1.0, 0.01}});
  return s;
}

struct Beam {
  Settings settings = cantilever();
  PointData data = initPointData(mfem::test::beamMesh(), settings.kernel, settings.support, settings.material.density);
  std::vector<std::uint8_t> fixed = fixedPoints(data, settings);
  StiffnessRows rows = stiffnessRows(data, fixed);
};

}  // namespace

TEST(StiffnessRows, OneAtRestAndTheModelsStiffeningWhenStretchedAlike) {
  const Beam b;
  const std::size_t n = b.data.size();
  ASSERT_GT(n, 0u);
  EXPECT_NEAR(rowStiffening(b.data, b.rows, std::vector<Real>(n, 1.0)), 1.0, 1e-12);
  EXPECT_NEAR(guardStiffening(b.rows, std::vector<Real>(n, 1.0)), 1.0, 1e-12);
  const double s = stretchStiffening(b.settings.material, 1.4);
  EXPECT_NEAR(rowStiffening(b.data, b.rows, std::vector<Real>(n, s)), s, 1e-12 * s);
  for (std::size_t i = 0; i < n; ++i) {
    EXPECT_GE(b.rows.guard[i], 0.0);
    EXPECT_LE(b.rows.guard[i], 1.0 + 1e-12);
    if (b.fixed[i]) {
      EXPECT_EQ(b.rows.scale[i], 0.0) << "a fixed point's row is not the body's";
    }
  }
}

TEST(StiffnessRows, OneStretchedPointRaisesOnlyItsOwnRows) {
  const Beam b;
  const std::size_t n = b.data.size();
  double fewest = 2.0, highest = 0.0;  // the largest and smallest share among free points
  std::uint32_t soft = 0;
  for (std::uint32_t i = 0; i < n; ++i) {
    if (b.fixed[i]) continue;
    if (b.rows.guard[i] < fewest) fewest = b.rows.guard[i], soft = i;
    highest = std::max(highest, b.rows.guard[i]);
  }
  ASSERT_LT(fewest, 0.9) << "every point carries the whole spectrum: nothing to show";
  std::vector<Real> s(n, 1.0);
  s[soft] = 3.0;
  const double plan = rowStiffening(b.data, b.rows, s), guard = guardStiffening(b.rows, s);
  EXPECT_GE(plan, 1.0);
  EXPECT_LT(plan, 3.0) << "the worst point's stiffening, as the uniform bound says";
  EXPECT_GE(guard, plan * (1.0 - 1e-12)) << "the guard bounds the plan from above";
  EXPECT_LE(guard, 3.0 * (1.0 + 1e-12));
  EXPECT_NEAR(guard, std::max(highest, 3.0 * fewest), 1e-12);
  s[soft] = std::numeric_limits<Real>::quiet_NaN();
  EXPECT_TRUE(std::isinf(rowStiffening(b.data, b.rows, s)));
  EXPECT_TRUE(std::isinf(guardStiffening(b.rows, s)));
}

TEST(StiffnessRows, TheCpuSolversPlanCountsWithTheRowStiffening) {
  Beam b;
  b.settings.gravity = glm::dvec3(0.0);
  cpu::CpuSolver solver(mfem::test::beamMesh(), b.settings);
  std::vector<glm::dvec3> x = solver.pointData().restPosition;
  for (glm::dvec3& p : x) p = glm::dvec3(p.x, p.y, p.z * (1.0 + 0.3 * p.z));  // stretched more towards the tip
  solver.setState(x, std::vector<glm::dvec3>(x.size(), glm::dvec3(0.0)));
  const double uniform = stretchStiffening(b.settings.material, solver.maxStretch());
  ASSERT_GT(uniform, 1.2);
  EXPECT_GE(solver.stiffening(), 1.0);
  EXPECT_LE(solver.stiffening(), uniform * (1.0 + 1e-12));
  EXPECT_EQ(solver.substepsPerFrame(), substepsPerFrameAt(solver.settings(), solver.stabilityScale(), solver.stiffening()));
  EXPECT_LE(solver.substepsPerFrame(), substepsPerFrame(solver.settings(), solver.stabilityScale(), solver.maxStretch()));
  solver.reset();
  EXPECT_EQ(solver.stiffening(), 1.0);
}

TEST(StiffnessRows, RiseIsOneAtRestAndGrowsByGammaTimesAUniformStiffening) {
  const Beam b;
  const std::size_t n = b.data.size();
  constexpr double kGamma = 2.5;
  EXPECT_NEAR(rowRiseStiffening(b.data, b.rows, std::vector<Real>(n, 1.0), kGamma), 1.0, 1e-12);
  // Every row scales by s, so the largest increase is the largest row's: (s - 1) of max g(1).
  EXPECT_NEAR(rowRiseStiffening(b.data, b.rows, std::vector<Real>(n, 3.0), kGamma), 1.0 + kGamma * 2.0, 1e-12);
  std::vector<Real> s(n, 1.0);
  s[n / 2] = std::numeric_limits<Real>::infinity();
  EXPECT_TRUE(std::isinf(rowRiseStiffening(b.data, b.rows, s, kGamma)));
}

TEST(StiffnessRows, RiseBoundsTheSpectrumOfALocallyStiffenedBody) {
  // Weyl's inequality with Gershgorin's rows on the increase: the free beam (c = 0) with its points'
  // moduli scaled by s_i (V_i s_i in the energy, the masses kept) has omega_max^2 at most
  // omega_rest^2 rowRiseStiffening(s) at gamma = StepPolicy::rowRiseScale. Stiffened near one end
  // (the part of the spectrum a thin limb holds), in the middle, and at one point.
  Beam b;
  b.settings.fixed.clear();
  b.settings.material.stabilization = 0.0;
  b.settings.material.kv = 0.2 * b.settings.material.E;
  b.fixed.assign(b.data.size(), 0);
  b.rows = stiffnessRows(b.data, b.fixed);
  const std::size_t n = b.data.size();
  const double rest = estimateRestSpectrum(b.data, b.settings.material).omegaSquared;
  StabilityScale scale;
  scale.restOmegaSquared = rest;
  const double gamma = rowRiseScale(b.settings, scale, b.rows.largest);
  ASSERT_TRUE(std::isfinite(gamma));
  EXPECT_GT(gamma, 1.0) << "Gershgorin's rows bound the rest spectrum from above";
  double zMax = 0.0;
  for (const glm::dvec3& p : b.data.restPosition) zMax = std::max(zMax, p.z);
  const auto stiffened = [&](auto inside, double factor) {
    std::vector<Real> s(n, 1.0);
    for (std::size_t i = 0; i < n; ++i)
      if (inside(b.data.restPosition[i], i)) s[i] = factor;
    return s;
  };
  const std::vector<std::vector<Real>> cases = {
      stiffened([&](const glm::dvec3& p, std::size_t) { return p.z > 0.8 * zMax; }, 4.0),
      stiffened([&](const glm::dvec3& p, std::size_t) { return std::abs(p.z - 0.5 * zMax) < 0.1 * zMax; }, 2.0),
      stiffened([&](const glm::dvec3&, std::size_t i) { return i == n / 3; }, 30.0)};
  for (std::size_t c = 0; c < cases.size(); ++c) {
    PointData scaled = b.data;
    for (std::size_t i = 0; i < n; ++i) scaled.volume[i] *= cases[c][i];
    const double actual = estimateRestSpectrum(scaled, b.settings.material).ritz;  // a lower bound of it
    const double bound = rest * rowRiseStiffening(b.data, b.rows, cases[c], gamma);
    EXPECT_GT(actual, rest * 1.001) << "case " << c << ": the stiffening must raise the spectrum to test the bound";
    EXPECT_LE(actual, bound) << "case " << c;
    if (c == 2) {  // why the guard does not take the plan's ratio: a local rise it does not bound
      EXPECT_LT(rest * rowStiffening(b.data, b.rows, cases[c]), actual);
    }
  }
}
