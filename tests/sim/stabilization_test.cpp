// The tet stabilisation (material.stabilization, sim/core/point_response.h): what it must leave alone
// (linear fields, rigid motions, momentum) and what it must do (force = -dE/dx, and cost energy for
// the saw-tooth modes that nodal integration lets through).
#include "sim/cpu/cpu_solver.h"
#include "sim/core/point_response.h"

#include "energy_gradient.h"
#include "lattice.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <random>

using namespace mfem::sim;
using namespace mfem::sim::cpu;

namespace {

Settings freeSettings(double c) {
  Settings s;
  s.material = {1e5, 0.45, 1000.0, 0.0, 0.0, c};
  s.gravity = Vec3(0.0);
  return s;
}

std::vector<Vec3> jittered(const PointData& d, double amp, unsigned seed) {
  return mfem::test::deformedLattice(d, amp, seed, 0.3);
}

}  // namespace

TEST(Stabilization, AffineFieldFeelsNothing) {
  // F_t and every MLS F are exact for x = A X + b: D_t = 0 up to round-off, so the forces and the
  // energy are those of the plain solver.
  const auto mesh = mfem::test::latticeMesh({4, 4, 5}, {0.3, 0.3, 0.4});
  CpuSolver plain(mesh, freeSettings(0.0)), stabilized(mesh, freeSettings(1.0));
  const Mat3 A(Vec3(1.1, 0.05, -0.02), Vec3(0.03, 0.93, 0.04), Vec3(-0.05, 0.02, 1.07));
  std::vector<Vec3> x(plain.pointData().size());
  for (std::size_t i = 0; i < x.size(); ++i) x[i] = A * plain.pointData().restPosition[i] + Vec3(0.2, -0.1, 0.3);
  plain.setState(x, std::vector<Vec3>(x.size(), Vec3(0.0)));
  stabilized.setState(x, std::vector<Vec3>(x.size(), Vec3(0.0)));
  const auto f0 = plain.internalForces(), f1 = stabilized.internalForces();
  ASSERT_GT(mfem::test::sumNorm(f0), 1.0);  // the stretch loads the lattice
  constexpr double kRoundOff = 1e-10;  // relative to sum |f|: the MLS sums' round-off times k
  for (std::size_t i = 0; i < x.size(); ++i) EXPECT_LT(glm::length(f1[i] - f0[i]), kRoundOff * mfem::test::sumNorm(f0)) << i;
  EXPECT_NEAR(stabilized.elasticEnergy(), plain.elasticEnergy(), kRoundOff * plain.elasticEnergy());
}

TEST(Stabilization, ScaleMultipliesTheTetTermAlone) {
  // PointData::stabilizationScale s (a coarsened simulation's) gives exactly the tet term of c s:
  // the solver at (c, s) has the forces and the energy of the solver at (c s, 1).
  const auto mesh = mfem::test::beamMesh();
  CpuSolver scaled(mesh, freeSettings(0.8), 1, false, 0.25), reference(mesh, freeSettings(0.2));
  CpuSolver unscaled(mesh, freeSettings(0.8));
  EXPECT_EQ(scaled.pointData().stabilizationScale, 0.25);
  const auto x = jittered(scaled.pointData(), 0.02, 5);
  for (CpuSolver* s : {&scaled, &reference, &unscaled}) s->setState(x, std::vector<Vec3>(x.size(), Vec3(0.0)));
  const auto fs = scaled.internalForces(), fr = reference.internalForces(), fu = unscaled.internalForces();
  double apart = 0.0;
  for (std::size_t i = 0; i < x.size(); ++i) {
    EXPECT_LT(glm::length(fs[i] - fr[i]), 1e-10 * mfem::test::sumNorm(fr)) << i;
    apart += glm::length(fu[i] - fr[i]);
  }
  EXPECT_GT(apart, 1e-3 * mfem::test::sumNorm(fr)) << "the saw-tooth should load the tet term, or the test proves nothing";
  EXPECT_NEAR(scaled.elasticEnergy(), reference.elasticEnergy(), 1e-10 * reference.elasticEnergy());
  EXPECT_NEAR(scaled.stableDt(), reference.stableDt(), 1e-9 * reference.stableDt());
}

TEST(Stabilization, CoarsenedScaleKeepsTheLoadedSpacingsStrength) {
  EXPECT_DOUBLE_EQ(coarsenedStabilizationScale(0.2, 0.5), 0.4);  // coarser points: k times the spacing kept
  EXPECT_DOUBLE_EQ(coarsenedStabilizationScale(0.5, 0.2), 1.0);  // finer: c as it is
  EXPECT_DOUBLE_EQ(coarsenedStabilizationScale(0.3, 0.3), 1.0);
  EXPECT_THROW(coarsenedStabilizationScale(0.0, 0.3), std::invalid_argument);
  EXPECT_THROW(coarsenedStabilizationScale(0.3, std::nan("")), std::invalid_argument);
  EXPECT_THROW(CpuSolver(mfem::test::beamMesh(), freeSettings(0.4), 1, false, 0.0), std::invalid_argument);
  EXPECT_THROW(CpuSolver(mfem::test::beamMesh(), freeSettings(0.4), 1, false, 1.5), std::invalid_argument);
}

TEST(Stabilization, ForcesSumToZeroWithZeroTorque) {
  CpuSolver solver(mfem::test::beamMesh(), freeSettings(0.5));
  mfem::test::expectForcesSumToZeroWithZeroTorque(solver, jittered(solver.pointData(), 0.02, 3));
}

TEST(Stabilization, ForceIsMinusTheEnergyGradient) {
  // Central differences of elasticEnergy (StVK + stabilisation) against internalForces.
  CpuSolver solver(mfem::test::latticeMesh({3, 3, 4}, {0.2, 0.2, 0.3}), freeSettings(0.5));
  mfem::test::expectForceIsMinusEnergyGradient(solver, jittered(solver.pointData(), 0.01, 5));
}

TEST(Stabilization, SawToothCostsEnergyTheMlsGradientMisses) {
  // Alternating offsets of the interior points: the MLS gradient averages ~40 neighbours and sees
  // little of it; the tets see all of it.
  const auto mesh = mfem::test::latticeMesh({6, 6, 6}, {0.25, 0.25, 0.25});
  CpuSolver plain(mesh, freeSettings(0.0)), stabilized(mesh, freeSettings(0.3));
  const PointData& d = plain.pointData();
  const double spacing = 0.05, amp = 0.02 * spacing;
  std::vector<Vec3> x = d.restPosition;
  for (std::size_t i = 0; i < x.size(); ++i) {
    const glm::ivec3 g = glm::ivec3(glm::round(d.restPosition[i] / spacing));
    x[i].x += ((g.x + g.y + g.z) % 2 ? amp : -amp);
  }
  plain.setState(x, std::vector<Vec3>(x.size(), Vec3(0.0)));
  stabilized.setState(x, std::vector<Vec3>(x.size(), Vec3(0.0)));
  // The regular lattice's symmetric neighbourhoods see part of the saw-tooth (irregular meshes see
  // less), so the claim is a modest one: the tet term at least triples the energy.
  EXPECT_GT(stabilized.elasticEnergy(), 3.0 * plain.elasticEnergy());
}

TEST(Stabilization, UndampedEnergyIsConserved) {
  // A quadratic energy of u with exact forces: leap-frog keeps 1/2 sum m v_{n-1/2} . v_{n+1/2} + U(x_n)
  // (CpuSolver.UndampedBeamEnergyStaysBoundedAtTheAutomaticDt explains the product form).
  CpuSolver solver(mfem::test::latticeMesh({4, 4, 6}, {0.2, 0.2, 0.3}), freeSettings(0.3));
  solver.setState(jittered(solver.pointData(), 0.002, 9), std::vector<Vec3>(solver.pointData().size(), Vec3(0.0)));
  const double worst = mfem::test::worstLeapfrogEnergyDrift(solver, 0.5 * solver.stableDt(), 2000);
  constexpr double kDrift = 0.01;  // StVK's nonlinearity at a 0.2 % strain; the stabilisation is exact-quadratic
  EXPECT_LT(worst, kDrift);
  RecordProperty("worstRelativeEnergyError", std::to_string(worst));
}

TEST(FoldedMeshMeter, CountsTetsWithNegativeDeformedVolume) {
  CpuSolver solver(mfem::test::beamMesh(), freeSettings(0.0));
  EXPECT_EQ(solver.invertedTets(), 0u);
  // Mirror the body through the plane x = 0: every tet's orientation flips.
  std::vector<Vec3> x = solver.pointData().restPosition;
  for (Vec3& p : x) p.x = -p.x;
  solver.setState(x, std::vector<Vec3>(x.size(), Vec3(0.0)));
  EXPECT_EQ(solver.invertedTets(), solver.pointData().tets.size());
}

TEST(Stabilization, PairFormIsTheTetForm) {
  // The substeps' pair form (stabilizationForces, one loop over each point's tet pairs) against the
  // tet form (tetDifference, stabilizationResponse) at a deformed state: the same sums regrouped.
  CpuSolver solver(mfem::test::beamMesh(), freeSettings(0.5));
  const PointData& d = solver.pointData();
  const auto x = jittered(d, 0.03, 11);
  std::vector<Mat3> F(d.size());
  for (std::uint32_t i = 0; i < d.size(); ++i) F[i] = core::deformationGradient(d, x, i);
  std::vector<Mat3> VD(d.tets.size());
  const std::vector<Vec3> u = core::displacements(d, x);
  for (std::uint32_t t = 0; t < d.tets.size(); ++t) VD[t] = core::tetDifference(d, u, F, t);
  const double k = core::stabilizationModulus(solver.settings().material, solver.pointData());
  double matrixScale = 0.0, forceScale = 0.0, matrixWorst = 0.0, forceWorst = 0.0;
  for (std::uint32_t p = 0; p < d.size(); ++p) {
    const core::StabilizationResponse tet = core::stabilizationResponse(d, VD, p, k);
    const core::StabilizationResponse pair = core::stabilizationForces(d, u, F, p, k);
    for (int c = 0; c < 3; ++c) {
      matrixScale = std::max(matrixScale, glm::length(tet.forceMatrix[c]));
      matrixWorst = std::max(matrixWorst, glm::length(pair.forceMatrix[c] - tet.forceMatrix[c]));
    }
    forceScale = std::max(forceScale, glm::length(tet.tetForce));
    forceWorst = std::max(forceWorst, glm::length(pair.tetForce - tet.tetForce));
  }
  ASSERT_GT(matrixScale, 0.0);
  ASSERT_GT(forceScale, 0.0);
  constexpr double kRoundOff = 1e-11;  // relative: double sums of O(10) terms in another order
  EXPECT_LT(matrixWorst, kRoundOff * matrixScale);
  EXPECT_LT(forceWorst, kRoundOff * forceScale);
}

TEST(Stabilization, TetPairsAreEachPointsTetNeighbourhood) {
  // Every point lists itself and each corner of its tets once, sorted, and the pair sums of the
  // gradients vanish (sum_a g_{t,a} = 0), which is what lets the pair form use u_q - u_p.
  CpuSolver solver(mfem::test::beamMesh(), freeSettings(0.5));
  const PointData& d = solver.pointData();
  ASSERT_EQ(d.tetPairOffset.size(), d.size() + 1);
  for (std::uint32_t p = 0; p < d.size(); ++p) {
    std::vector<std::uint32_t> expected;
    for (std::uint32_t e = d.pointTetOffset[p]; e < d.pointTetOffset[p + 1]; ++e)
      if (d.tetVolume[d.pointTets[e] / 4] > 0.0)  // shell tets carry no tet term (shell_penalty.h)
        for (int a = 0; a < 4; ++a) expected.push_back(d.tets[d.pointTets[e] / 4][a]);
    std::sort(expected.begin(), expected.end());
    expected.erase(std::unique(expected.begin(), expected.end()), expected.end());
    const std::vector<std::uint32_t> listed(d.tetPairs.begin() + d.tetPairOffset[p], d.tetPairs.begin() + d.tetPairOffset[p + 1]);
    ASSERT_EQ(listed, expected) << "point " << p;
    glm::dvec4 a(0.0), c(0.0), aScale(0.0);
    double bScale = 0.0;
    for (std::uint32_t e = d.tetPairOffset[p]; e < d.tetPairOffset[p + 1]; ++e) {
      a += d.tetPairA[e];
      c += d.tetPairC[e];
      aScale = glm::max(aScale, glm::abs(d.tetPairA[e]));
      bScale = std::max(bScale, std::abs(d.tetPairC[e].w));
    }
    double volume = 0.0;  // w sums each tet's volume once per corner
    for (std::uint32_t e = d.pointTetOffset[p]; e < d.pointTetOffset[p + 1]; ++e) volume += d.tetVolume[d.pointTets[e] / 4];
    constexpr double kRoundOff = 1e-12;
    EXPECT_LE(glm::length(glm::dvec3(a)), kRoundOff * glm::length(glm::dvec3(aScale))) << "sum_q a_pq, point " << p;
    EXPECT_NEAR(a.w, 4.0 * volume, kRoundOff * volume) << "sum_q w_pq, point " << p;
    EXPECT_NEAR(c.w, 0.0, kRoundOff * bScale) << "sum_q b_pq, point " << p;
  }
}
