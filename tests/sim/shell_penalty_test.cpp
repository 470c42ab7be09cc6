// The shell penalty (sim/core/shell_penalty.h), the stabilisation where a body is one tet thick:
// which tets and points it takes over, what it must leave alone (linear fields, rigid motions,
// momentum, rotations of the deformed state), force = -dE/dx, and what it must do (let bending
// through, stop the saw-tooth modes nodal integration lets through).
#include "sim/cpu/cpu_solver.h"
#include "sim/core/point_response.h"
#include "sim/core/shell_penalty.h"

#include "energy_gradient.h"
#include "lattice.h"
#include "mesh/boundary.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

using namespace mfem::sim;
using namespace mfem::sim::cpu;

namespace {

Settings freeSettings(double c) {
  Settings s;
  s.material = {1e5, 0.45, 1000.0, 0.0, 0.0, c};
  s.gravity = Vec3(0.0);
  return s;
}

// One cell thick: every vertex is on the boundary, so every tet is a shell tet.
mfem::mesh::TetMesh plateMesh() { return mfem::test::latticeMesh({7, 6, 2}, {0.6, 0.5, 0.08}); }

double shellEnergy(const PointData& d, const std::vector<Vec3>& x, double k) {
  const std::vector<Vec3> u = core::displacements(d, x);
  double e = 0.0;
  for (std::uint32_t r = 0; r < d.shellPoints.size(); ++r) e += core::shellEnergy(d, u, r, k);
  return e;
}

}  // namespace

TEST(ShellPenalty, TakesOverExactlyWhereTheBodyIsOneTetThick) {
  {
    CpuSolver plate(plateMesh(), freeSettings(0.4));
    const PointData& d = plate.pointData();
    EXPECT_EQ(d.shellTets, d.tets.size());
    EXPECT_TRUE(d.tetPairs.empty()) << "no tet carries the tet term";
    EXPECT_EQ(d.shellPoints.size(), d.size());
    EXPECT_EQ(d.shellGather.size(), d.shellStencil.size());
    for (std::uint32_t r = 0; r < d.shellPoints.size(); ++r) {
      const std::uint32_t i = d.shellPoints[r];
      ASSERT_EQ(d.shellStencil[d.shellOffset[r]], i) << "the stencil starts at its own point";
      std::uint32_t inside = 1;  // the point itself
      for (std::uint32_t e = d.neighbourOffset[i]; e < d.neighbourOffset[i + 1]; ++e)
        inside += glm::length(d.restPosition[d.neighbours[e]] - d.restPosition[i]) < core::kShellStencilRadius * d.support[i];
      EXPECT_EQ(d.shellOffset[r + 1] - d.shellOffset[r], inside) << "the neighbours within the stencil radius";
    }
  }
  // The beam is four points across: only tets at its edges span it, and only points whose every tet
  // does (at most its corners) carry the penalty; all of them lie on the boundary. Every tet that
  // spans the beam leaves the tet term, also one with a corner that is no shell point (that corner
  // keeps the term on its other tets), and every other tet keeps it.
  const auto mesh = mfem::test::beamMesh();
  CpuSolver beam(mesh, freeSettings(0.4));
  const PointData& d = beam.pointData();
  const auto boundary = mfem::mesh::boundaryVertices(mfem::mesh::boundaryFaces(mesh), mesh.position.size());
  EXPECT_GT(d.shellPoints.size(), 0u);
  EXPECT_LT(d.shellPoints.size(), d.size() / 4);
  EXPECT_GT(d.shellTets, 0u);
  EXPECT_LT(d.shellTets, d.tets.size() / 5);  // 60 of 450
  std::vector<bool> penalised(d.size(), false);
  for (std::uint32_t i : d.shellPoints) {
    penalised[i] = true;
    EXPECT_TRUE(boundary[i]) << i;
    for (std::uint32_t e = d.pointTetOffset[i]; e < d.pointTetOffset[i + 1]; ++e)
      EXPECT_EQ(d.tetVolume[d.pointTets[e] / 4], 0.0) << "point " << i << " keeps a tet-term tet";
  }
  std::size_t mixed = 0;  // shell tets with a corner that is no shell point
  for (std::size_t t = 0; t < d.tets.size(); ++t) {
    const glm::uvec4 c = d.tets[t];
    const bool across = boundary[c[0]] && boundary[c[1]] && boundary[c[2]] && boundary[c[3]];
    EXPECT_EQ(d.tetVolume[t] == 0.0, across) << "tet " << t;
    mixed += across && !(penalised[c[0]] && penalised[c[1]] && penalised[c[2]] && penalised[c[3]]);
  }
  EXPECT_GT(mixed, 0u) << "the beam's edge tets each have a corner that is no shell point";
}

TEST(ShellPenalty, AffineFieldAndRigidMotionFeelNothing) {
  // The ridge spares the constant and linear coefficients, so x = A X + b is fitted exactly.
  const auto mesh = plateMesh();
  CpuSolver plain(mesh, freeSettings(0.0)), stabilized(mesh, freeSettings(1.0));
  const PointData& d = stabilized.pointData();
  const Mat3 A(Vec3(1.1, 0.05, -0.02), Vec3(0.03, 0.93, 0.04), Vec3(-0.05, 0.02, 1.07));
  std::vector<Vec3> x(d.size());
  for (std::size_t i = 0; i < x.size(); ++i) x[i] = A * d.restPosition[i] + Vec3(0.2, -0.1, 0.3);
  plain.setState(x, std::vector<Vec3>(x.size(), Vec3(0.0)));
  stabilized.setState(x, std::vector<Vec3>(x.size(), Vec3(0.0)));
  const auto f0 = plain.internalForces(), f1 = stabilized.internalForces();
  ASSERT_GT(mfem::test::sumNorm(f0), 1.0);
  constexpr double kRoundOff = 1e-10;  // relative to sum |f|
  for (std::size_t i = 0; i < x.size(); ++i) EXPECT_LT(glm::length(f1[i] - f0[i]), kRoundOff * mfem::test::sumNorm(f0)) << i;
  const double k = core::stabilizationModulus(stabilized.settings().material, d);
  EXPECT_LT(shellEnergy(d, x, k), kRoundOff * plain.elasticEnergy());
}

TEST(ShellPenalty, ForcesSumToZeroWithZeroTorque) {
  CpuSolver solver(plateMesh(), freeSettings(0.5));
  mfem::test::expectForcesSumToZeroWithZeroTorque(solver, mfem::test::deformedLattice(solver.pointData(), 0.02, 3, 0.3));
}

TEST(ShellPenalty, ForceIsMinusTheEnergyGradient) {
  CpuSolver solver(plateMesh(), freeSettings(0.5));
  mfem::test::expectForceIsMinusEnergyGradient(solver, mfem::test::deformedLattice(solver.pointData(), 0.01, 5, 0.3));
}

TEST(ShellPenalty, RotatingTheDeformedStateKeepsItsEnergy) {
  CpuSolver solver(plateMesh(), freeSettings(0.5));
  const PointData& d = solver.pointData();
  const auto x = mfem::test::deformedLattice(d, 0.02, 7, 0.3);
  const double c = std::cos(0.7), s = std::sin(0.7);
  const Mat3 R(Vec3(c, s, 0.0), Vec3(-s, c, 0.0), Vec3(0.0, 0.0, 1.0));
  std::vector<Vec3> rotated(x.size());
  for (std::size_t i = 0; i < x.size(); ++i) rotated[i] = R * x[i] + Vec3(0.3, 0.0, -0.2);
  const double k = core::stabilizationModulus(solver.settings().material, d);
  const double e = shellEnergy(d, x, k);
  ASSERT_GT(e, 0.0);
  EXPECT_NEAR(shellEnergy(d, rotated, k), e, 1e-9 * e);
}

TEST(ShellPenalty, BendingPassesAndTheSawToothDoesNot) {
  // A quadratic bend of the plate is what the fit follows (only the ridge costs anything); a
  // saw-tooth of the same amplitude is what it cannot follow (measured: 8e-8 J against 0.57 J).
  CpuSolver plain(plateMesh(), freeSettings(0.0)), stabilized(plateMesh(), freeSettings(0.4));
  const PointData& d = stabilized.pointData();
  const double amp = 0.01, spacing = 0.1;
  std::vector<Vec3> bent = d.restPosition, saw = d.restPosition;
  for (std::size_t i = 0; i < d.size(); ++i) {
    const Vec3 X = d.restPosition[i];
    bent[i].z += amp * (X.x * X.x + 0.5 * X.y * X.y) / (0.6 * 0.6);
    const glm::ivec3 g = glm::ivec3(glm::round(X / Vec3(spacing, spacing, 0.08)));
    saw[i].x += (g.x + g.y) % 2 ? amp : -amp;  // in the plane, the same on both faces
  }
  const double k = core::stabilizationModulus(stabilized.settings().material, d);
  const double bending = shellEnergy(d, bent, k), sawTooth = shellEnergy(d, saw, k);
  EXPECT_LT(bending, 1e-3 * sawTooth) << "bending " << bending << " J, saw-tooth " << sawTooth << " J";
  plain.setState(saw, std::vector<Vec3>(saw.size(), Vec3(0.0)));
  stabilized.setState(saw, std::vector<Vec3>(saw.size(), Vec3(0.0)));
  // The plate has no tet-term tet: the solver's energy is the plain one plus exactly the penalty.
  EXPECT_NEAR(stabilized.elasticEnergy(), plain.elasticEnergy() + sawTooth, 1e-9 * plain.elasticEnergy());
}

TEST(ShellPenalty, UndampedEnergyIsConserved) {
  // As Stabilization.UndampedEnergyIsConserved, on the plate, whose stabilisation is the penalty alone.
  CpuSolver solver(plateMesh(), freeSettings(0.4));
  solver.setState(mfem::test::deformedLattice(solver.pointData(), 0.002, 9, 0.3),
                  std::vector<Vec3>(solver.pointData().size(), Vec3(0.0)));
  const double worst = mfem::test::worstLeapfrogEnergyDrift(solver, 0.5 * solver.stableDt(), 1000);
  EXPECT_LT(worst, 0.01);
  RecordProperty("worstRelativeEnergyError", std::to_string(worst));
}
