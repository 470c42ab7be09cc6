// The tet stabilisation (material.stabilization, sim/core/point_response.h): what it must leave alone
// (linear fields, rigid motions, momentum) and what it must do (force = -dE/dx, and cost energy for
// the saw-tooth modes that nodal integration lets through).
#include "sim/cpu/cpu_solver.h"
#include "sim/core/point_response.h"

#include "energy_gradient.h"
#include "lattice.h"

#include <gtest/gtest.h>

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

double sumNorm(const std::vector<Vec3>& f) {
  double s = 0.0;
  for (const Vec3& v : f) s += glm::length(v);
  return s;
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
  ASSERT_GT(sumNorm(f0), 1.0);  // the stretch loads the lattice
  constexpr double kRoundOff = 1e-10;  // relative to sum |f|: the MLS sums' round-off times k
  for (std::size_t i = 0; i < x.size(); ++i) EXPECT_LT(glm::length(f1[i] - f0[i]), kRoundOff * sumNorm(f0)) << i;
  EXPECT_NEAR(stabilized.elasticEnergy(), plain.elasticEnergy(), kRoundOff * plain.elasticEnergy());
}

TEST(Stabilization, ForcesSumToZeroWithZeroTorque) {
  CpuSolver solver(mfem::test::beamMesh(), freeSettings(0.5));
  const auto x = jittered(solver.pointData(), 0.02, 3);
  solver.setState(x, std::vector<Vec3>(x.size(), Vec3(0.0)));
  const auto f = solver.internalForces();
  Vec3 sum(0.0), torque(0.0);
  for (std::size_t i = 0; i < f.size(); ++i) {
    sum += f[i];
    torque += glm::cross(x[i], f[i]);
  }
  ASSERT_GT(sumNorm(f), 1.0);
  constexpr double kCancellation = 1e-12;
  EXPECT_LT(glm::length(sum), kCancellation * sumNorm(f));
  EXPECT_LT(glm::length(torque), kCancellation * sumNorm(f));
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
  // Measured 6.9x on this lattice at c = 0.3 with the former modulus c (4 mu + lambda) / 3 (the
  // regular lattice's symmetric neighbourhoods see part of it; irregular meshes see less); 3x is the claim.
  EXPECT_GT(stabilized.elasticEnergy(), 3.0 * plain.elasticEnergy());
}

TEST(Stabilization, UndampedEnergyIsConserved) {
  // A quadratic energy of u with exact forces: leap-frog keeps 1/2 sum m v_{n-1/2} . v_{n+1/2} + U(x_n)
  // (CpuSolver.UndampedBeamEnergyStaysBoundedAtTheAutomaticDt explains the product form).
  CpuSolver solver(mfem::test::latticeMesh({4, 4, 6}, {0.2, 0.2, 0.3}), freeSettings(0.3));
  solver.setState(jittered(solver.pointData(), 0.002, 9), std::vector<Vec3>(solver.pointData().size(), Vec3(0.0)));
  const double e0 = solver.elasticEnergy(), dt = 0.5 * solver.stableDt();
  double worst = 0.0;
  for (int k = 0; k < 2000; ++k) {
    const double U = solver.elasticEnergy();
    const std::vector<Vec3> before = solver.velocity();
    solver.substep(dt);
    double K = 0.0;
    for (std::size_t i = 0; i < before.size(); ++i) K += 0.5 * solver.pointData().mass[i] * glm::dot(before[i], solver.velocity()[i]);
    if (k > 0) worst = std::max(worst, std::abs(K + U - e0) / e0);
  }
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
