// core::stiffnessRows / rowStiffening / guardStiffening (src/sim/core/stiffness_rows.h): the substep
// rule's per-point share of the spectrum. 1 at rest, the model's stiffening for a body stretched alike
// everywhere, less than the worst point's for one stretched point, the guard never below the plan,
// a blown-up point non-finite; and the CPU solver's rule through them.
#include "sim/core/stiffness_rows.h"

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
