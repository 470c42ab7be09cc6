// Tests src/sim/fem/static_solve.cpp: closed forms on a hand-built bar, then REFERENCE.md's beam sags.
#include "sim/fem/corotated_fem.h"

#include "datasets.h"
#include "fem_test_meshes.h"

#include <gtest/gtest.h>

namespace mfem::fem {
namespace {

const glm::dvec3 kGravity(0.0, 0.0, -9.81);

// REFERENCE.md: linear tets on these meshes give b20 7.31 mm, b40 11.66 mm (E 1e8, nu 0.3, rho 1000).
double benchmarkSag(const std::filesystem::path& node) {
  const test::Beam beam = test::loadBeam(node);
  CorotatedFem fem(beam.mesh, Material{}, beam.fixed, kGravity);
  const StaticResult r = fem.solveStatic();
  EXPECT_TRUE(r.converged) << "residual " << r.relativeResidual << " after " << r.iterations << " iterations";
  const glm::dvec3 u = fem.displacement(beam.tip);
  constexpr double kSymmetryTol = 1e-9;  // m; the meshes are mirror-symmetric in y, so u_y is round-off
  EXPECT_LT(std::abs(u.y), kSymmetryTol);
  return -u.z;
}

TEST(StaticSolve, B20SagMatchesLinearTetReference) {
  MFEM_REQUIRE_SHARED("beam_benchmark/b20.node", node);
  constexpr double kRelTol = 0.01;  // REFERENCE.md quotes 3 significant digits; the brief asks 1%
  EXPECT_NEAR(benchmarkSag(node), 7.31e-3, kRelTol * 7.31e-3);
}

TEST(StaticSolve, B40SagMatchesLinearTetReference) {
  MFEM_REQUIRE_SHARED("beam_benchmark/b40.node", node);
  constexpr double kRelTol = 0.01;  // as above
  EXPECT_NEAR(benchmarkSag(node), 11.66e-3, kRelTol * 11.66e-3);
}

TEST(StaticSolve, UniaxialBarMatchesHookesLaw) {
  // A bar along x, end x = 0 clamped, gravity along +x: linear elasticity (nu = 0 so no lateral
  // contraction) gives u(L) = rho g L^2 / (2 E).
  const mesh::TetMesh m = test::makeBoxMesh(8, 1, 1, {1.0, 0.1, 0.1});
  const Material material{.youngModulus = 1e7, .poissonRatio = 0.0, .density = 1000.0};
  CorotatedFem fem(m, material, test::verticesAtXZero(m), {9.81, 0.0, 0.0});
  const StaticResult r = fem.solveStatic();
  ASSERT_TRUE(r.converged);
  const double expected = 1000.0 * 9.81 * 1.0 / (2.0 * 1e7);
  double sum = 0.0;
  int count = 0;
  for (std::size_t i = 0; i < fem.vertexCount(); ++i) {
    if (m.position[i].x != 1.0) continue;
    sum += fem.displacement(i).x;
    ++count;
  }
  ASSERT_EQ(count, 4);
  // The 6-tet split is not symmetric, so its shear coupling scatters the 4 end corners by ~4%;
  // their mean carries the 1D answer (measured 0.1% off).
  constexpr double kRelTol = 0.005;
  EXPECT_NEAR(sum / count, expected, kRelTol * expected);
}

TEST(StaticSolve, SagScalesInverselyWithStiffness) {
  const mesh::TetMesh m = test::makeBoxMesh(10, 1, 1, {1.0, 0.1, 0.1});
  auto sag = [&](double e) {
    CorotatedFem fem(m, Material{.youngModulus = e}, test::verticesAtXZero(m), kGravity);
    EXPECT_TRUE(fem.solveStatic().converged);
    return -fem.displacement(m.position.size() - 1).z;
  };
  const double soft = sag(1e8), stiff = sag(1e10);
  ASSERT_GT(soft, 1e-4);
  // Small deflections: the corotated solve is linear to O(rotation^2) ~ (sag / L)^2.
  constexpr double kRelTol = 1e-3;
  EXPECT_NEAR(soft / stiff, 100.0, kRelTol * 100.0);
}

TEST(StaticSolve, NoLoadStaysAtRest) {
  const mesh::TetMesh m = test::makeBoxMesh(3, 1, 1, {0.3, 0.1, 0.1});
  CorotatedFem fem(m, Material{}, test::verticesAtXZero(m), glm::dvec3(0.0));
  const StaticResult r = fem.solveStatic();
  EXPECT_TRUE(r.converged);
  EXPECT_EQ(r.iterations, 0);
  EXPECT_EQ((fem.positions() - fem.restPositions()).norm(), 0.0);
}

}  // namespace
}  // namespace mfem::fem
