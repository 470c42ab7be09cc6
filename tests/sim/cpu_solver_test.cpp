#include "sim/cpu/cpu_solver.h"

#include "lattice.h"
#include "mesh/generate_beam.h"
#include "sim/core/point_response.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <random>

using namespace mfem::sim;
using namespace mfem::sim::cpu;

namespace {

Settings freeSettings(double E = 1e5, double nu = 0.3) {
  Settings s;
  s.material = {E, nu, 1000.0, 0.0, 0.0};
  s.gravity = Vec3(0.0);
  return s;
}

Mat3 rotation(Vec3 axis, Real angle) {
  axis = glm::normalize(axis);
  const Real c = std::cos(angle), s = std::sin(angle);
  const Mat3 K(Vec3(0, axis.z, -axis.y), Vec3(-axis.z, 0, axis.x), Vec3(axis.y, -axis.x, 0));
  return Mat3(1.0) + s * K + (1 - c) * K * K;
}

std::vector<Vec3> deformed(const PointData& d, double amp, unsigned seed) {
  return mfem::test::deformedLattice(d, amp, seed, 0.2);
}

void momenta(const CpuSolver& s, Vec3& P, Vec3& L) {
  P = L = Vec3(0.0);
  for (std::size_t i = 0; i < s.position().size(); ++i) {
    const double m = s.pointData().mass[i];
    P += m * s.velocity()[i];
    L += m * glm::cross(s.position()[i], s.velocity()[i]);
  }
}

}  // namespace

TEST(CpuSolver, RigidMotionGivesZeroForce) {
  CpuSolver solver(mfem::test::beamMesh(), freeSettings());
  const Mat3 R = rotation({1.0, -2.0, 0.5}, M_PI / 2);
  std::vector<Vec3> x(solver.pointData().size());
  for (std::size_t i = 0; i < x.size(); ++i) x[i] = R * solver.pointData().restPosition[i] + Vec3(3, -1, 2);
  solver.setState(x, std::vector<Vec3>(x.size(), Vec3(0.0)));
  // Force scale: E * V_i / h ~ 1e5 * 1e-3 / 0.25 = 0.4 N; round-off in R^T R - I is ~1e-15.
  constexpr double kForce = 1e-9;
  for (const Vec3& f : solver.internalForces()) EXPECT_LT(glm::length(f), kForce);
  constexpr double kEnergy = 1e-18;  // quadratic in a ~1e-15 strain
  EXPECT_LT(solver.elasticEnergy(), kEnergy);
}

TEST(CpuSolver, InternalForcesSumToZeroWithZeroTorque) {
  Settings s = freeSettings();
  s.material.kv = 5e4;  // include the volume term: its cofactor form must also be torque-free
  CpuSolver solver(mfem::test::beamMesh(), s);
  const auto x = deformed(solver.pointData(), 0.03, 1);
  solver.setState(x, std::vector<Vec3>(x.size(), Vec3(0.0)));
  Vec3 sum(0.0), torque(0.0);
  double scale = 0.0;
  const auto f = solver.internalForces();
  for (std::size_t i = 0; i < f.size(); ++i) {
    sum += f[i];
    torque += glm::cross(x[i], f[i]);
    scale += glm::length(f[i]);
  }
  ASSERT_GT(scale, 1.0);  // the deformation must actually load the beam
  constexpr double kCancellation = 1e-12;  // relative to sum |f_i|: round-off of the pair cancellation
  EXPECT_LT(glm::length(sum), kCancellation * scale);
  EXPECT_LT(glm::length(torque), kCancellation * scale);
}

TEST(CpuSolver, MomentumConservedOverTenThousandSteps) {
  CpuSolver solver(mfem::test::latticeMesh({3, 3, 3}, {0.2, 0.2, 0.2}), freeSettings(2e4, 0.3));
  const auto& d = solver.pointData();
  std::vector<Vec3> v(d.size());
  for (std::size_t i = 0; i < d.size(); ++i) v[i] = Vec3(0.1, -0.2, 0.05) + glm::cross(Vec3(0.5, 1.0, -0.3), d.restPosition[i]);
  solver.setState(deformed(d, 0.01, 2), v);
  Vec3 P0, L0, P, L;
  momenta(solver, P0, L0);
  const double dt = solver.stableDt();
  for (int k = 0; k < 10000; ++k) solver.substep(dt);
  momenta(solver, P, L);
  // Kick-drift conserves both exactly when the forces sum to zero with zero torque; what is left is
  // 10^4 steps of round-off on momenta of order 1 kg m/s.
  constexpr double kDrift = 1e-9;
  EXPECT_LT(glm::length(P - P0), kDrift);
  EXPECT_LT(glm::length(L - L0), kDrift);
  for (const Vec3& x : solver.position()) ASSERT_TRUE(std::isfinite(x.x + x.y + x.z));
}

TEST(CpuSolver, ResultsIdenticalForAnyThreadCount) {
  Settings s = freeSettings();
  s.gravity = Vec3(0, -9.81, 0);
  s.fixed = {{Vec3(-1), Vec3(1, 1, 1e-6)}};
  CpuSolver one(mfem::test::beamMesh(), s, 1), many(mfem::test::beamMesh(), s, 3);
  for (int k = 0; k < 3; ++k) {
    one.step();
    many.step();
  }
  EXPECT_EQ(one.position(), many.position());  // bitwise: each point writes only its own outputs
  EXPECT_EQ(one.velocity(), many.velocity());
}

TEST(CpuSolver, IsotropicUnderRotatedStretch) {
  CpuSolver solver(mfem::test::latticeMesh({4, 4, 4}, {0.3, 0.3, 0.3}), freeSettings(1e5, 0.3));
  const auto& d = solver.pointData();
  auto energyFor = [&](const Mat3& B) {
    std::vector<Vec3> x(d.size());
    for (std::size_t i = 0; i < d.size(); ++i) x[i] = B * d.restPosition[i];
    solver.setState(x, std::vector<Vec3>(d.size(), Vec3(0.0)));
    return solver.elasticEnergy();
  };
  const Mat3 Dx(Vec3(1.02, 0, 0), Vec3(0, 1, 0), Vec3(0, 0, 1));
  const Mat3 R = rotation({0.4, 1.0, -0.6}, 0.9);
  const double ex = energyFor(Dx), er = energyFor(R * Dx * glm::transpose(R));
  // Closed form: psi = (mu + lambda/2) Exx^2 over the total volume 0.027 m^3.
  const double Exx = 0.5 * (1.02 * 1.02 - 1), mu = 1e5 / 2.6, lambda = 1e5 * 0.3 / (1.3 * 0.4);
  constexpr double kRelative = 1e-10;  // MLS is exact for affine fields; round-off only
  EXPECT_NEAR(ex, (mu + 0.5 * lambda) * Exx * Exx * 0.027, kRelative * ex);
  EXPECT_NEAR(er, ex, kRelative * ex);
}

// Worst |H - H0| / H0 of the undamped, slightly bent beam over 10,000 substeps of the automatic dt
// with the given spectral safety factor.
double worstEnergyError(double safety) {
  Settings s = freeSettings(1e5, 0.3);
  s.fixed = {{Vec3(-1), Vec3(1, 1, 1e-6)}};
  s.spectralSafety = safety;
  CpuSolver solver(mfem::test::beamMesh(), s, 0);
  std::vector<Vec3> x = solver.pointData().restPosition;
  for (Vec3& p : x) p.y += 0.01 * p.z * p.z;  // small bend of the free end, 1 cm at the tip
  solver.setState(x, std::vector<Vec3>(x.size(), Vec3(0.0)));
  const double e0 = solver.elasticEnergy(), dt = solver.stableDt();
  EXPECT_GT(e0, 0.0);
  // Leap-frog's velocities live at half steps; the energy it conserves (exactly, for a linear
  // system) is 1/2 sum m v_{n-1/2} . v_{n+1/2} + U(x_n). With v_{n+1/2}^2 instead the bookkeeping
  // alone swings by O(omega dt) in the stiff modes (measured +-5% here), which is not drift.
  double worst = 0.0;
  for (int k = 0; k < 10000; ++k) {
    const double U = solver.elasticEnergy();
    const std::vector<Vec3> before = solver.velocity();
    solver.substep(dt);
    double K = 0.0;
    for (std::size_t i = 0; i < before.size(); ++i)
      K += 0.5 * solver.pointData().mass[i] * glm::dot(before[i], solver.velocity()[i]);
    if (k > 0) worst = std::max(worst, std::abs(K + U - e0) / e0);
  }
  return worst;
}

TEST(CpuSolver, UndampedBeamEnergyStaysBoundedAtTheAutomaticDt) {
  // StVK is not linear, so near the leap-frog limit energy wanders between modes: at the default
  // 0.8 of the limit it stays within a few per cent (a slow loss, no growth), at half the limit
  // within 1 % (measured values in the test's properties).
  constexpr double kAtDefault = 0.05, kAtHalf = 0.01;
  const double atDefault = worstEnergyError(Settings{}.spectralSafety), atHalf = worstEnergyError(0.5);
  EXPECT_LT(atDefault, kAtDefault);
  EXPECT_LT(atHalf, kAtHalf);
  RecordProperty("worstRelativeEnergyErrorDefault", std::to_string(atDefault));
  RecordProperty("worstRelativeEnergyErrorAtHalf", std::to_string(atHalf));
  std::printf("worst relative energy error: %.4f at the default safety, %.4f at 0.5\n", atDefault, atHalf);
}

TEST(CpuSolver, FixedPointsStayAtRest) {
  Settings s = freeSettings();
  s.gravity = Vec3(0, -9.81, 0);
  s.fixedIndices = {0, 5};
  CpuSolver solver(mfem::test::latticeMesh({3, 3, 3}, {0.2, 0.2, 0.2}), s);
  for (int k = 0; k < 5; ++k) solver.step();
  EXPECT_EQ(solver.position()[0], solver.pointData().restPosition[0]);
  EXPECT_EQ(solver.position()[5], solver.pointData().restPosition[5]);
  EXPECT_LT(solver.position()[26].y, solver.pointData().restPosition[26].y);  // the rest falls
  s.fixedIndices = {27};
  EXPECT_THROW(solver.setSettings(s), std::invalid_argument);
}

TEST(CpuSolver, InvalidSettingsThrow) {
  const auto mesh = mfem::test::latticeMesh({2, 2, 2}, {1, 1, 1});
  Settings s = freeSettings();
  s.material.nu = 0.5;
  EXPECT_THROW(CpuSolver(mesh, s), std::invalid_argument);
  s = freeSettings();
  s.dt = 0.0;
  EXPECT_THROW(CpuSolver(mesh, s), std::invalid_argument);
  s = freeSettings();
  s.material.E = -1.0;
  EXPECT_THROW(CpuSolver(mesh, s), std::invalid_argument);
}

namespace {
// Sets the state to the rest positions stretched by `factor` about their centre, zero velocity.
void stretchAboutCentre(CpuSolver& solver, double factor) {
  std::vector<Vec3> x = solver.pointData().restPosition;
  Vec3 centre(0.0);
  for (const Vec3& p : x) centre += p / double(x.size());
  for (Vec3& p : x) p = centre + factor * (p - centre);
  solver.setState(x, std::vector<Vec3>(x.size(), Vec3(0.0)));
}
}  // namespace

TEST(CpuSolver, StretchedStateNeedsMoreSubsteps) {
  CpuSolver solver(mfem::test::beamMesh(), freeSettings(1e5, 0.3));
  stretchAboutCentre(solver, 3.0);
  constexpr double kStretch = 1e-9;  // an affine stretch is reproduced exactly by the MLS gradient
  EXPECT_NEAR(solver.maxStretch(), 3.0, kStretch);
  const int atRest = substepsPerFrame(solver.settings(), solver.stabilityScale());
  const double dtAtRest = stableDt(solver.settings(), solver.stabilityScale());
  constexpr double kRelative = 1e-12;  // the same closed form
  // sqrt(stretchStiffening(3)) = sqrt(21) = 4.6 (the material has no damping)
  EXPECT_NEAR(solver.stableDt(), dtAtRest / std::sqrt(21.0), kRelative * dtAtRest);
  EXPECT_GT(solver.substepsPerFrame(), 3 * atRest);
  solver.reset();
  EXPECT_EQ(solver.maxStretch(), 1.0);
  EXPECT_EQ(solver.substepsPerFrame(), atRest);
}

TEST(CpuSolver, StronglyStretchedBodyRecoilsWithoutBlowingUp) {
  // Released from twice its size (undamped), StVK's tangent stiffness is 5.5x the rest one: with
  // the rest-state substep (2.3x too long) the stretch reads 12 after 6 frames, then NaN.
  CpuSolver solver(mfem::test::beamMesh(), freeSettings(1e5, 0.3));
  stretchAboutCentre(solver, 2.0);
  for (int frame = 0; frame < 20; ++frame) {
    solver.step();
    for (const Vec3& x : solver.position()) ASSERT_TRUE(std::isfinite(x.x + x.y + x.z)) << "frame " << frame;
  }
  // The recoil scrambles the undamped beam (stretch ~4-6 measured over 60 frames); a blow-up
  // passes any bound within a frame or two.
  constexpr double kMaxStretch = 20.0;
  EXPECT_LT(solver.maxStretch(), kMaxStretch);
}

TEST(CpuSolver, ReSplitStepIsHeldAcrossFrames) {
  // REPORT section 4's block (25 cm, 216 points, E = 100 kPa, nu = 0.3, damping 2/s), neo-Hookean,
  // squeezed to a tenth of its height about its centre and released under the automatic rule. The
  // first frame re-splits (the guard's stretch bound rises as it springs open). When every frame
  // started again at the plan's step, a step length that followed the state through each oscillation
  // pumped energy into it: after 5 s 102 points still had |det F - 1| up to 0.64 and 10 render tets
  // were folded, where the same plan at a fixed step within each frame (no re-split at all) came to rest.
  constexpr double kSide = 0.25, kCentre = 0.5 * kSide;
  Settings s = freeSettings(1e5, 0.3);
  s.material.damping = 2.0;
  s.material.model = MaterialModel::NeoHookean;
  CpuSolver solver(mfem::mesh::generateBeam(6, 6, 6, kSide, kSide, kSide), s, 0);
  std::vector<Vec3> x = solver.position();
  for (Vec3& p : x) p.y = kCentre + 0.1 * (p.y - kCentre);
  solver.setState(x, std::vector<Vec3>(x.size(), Vec3(0.0)));
  const SubstepPlan first = solver.substepPlan();
  solver.step(first);
  ASSERT_GT(solver.substepsRun(), first.count) << "the first frame must re-split, or the case tests nothing";
  const int ran = solver.substepsRun();
  EXPECT_GE(solver.substepsPerFrame(), ran) << "the next frame starts at the re-split's step";
  for (int frame = 1; frame < 300; ++frame) solver.step();
  double worst = 0.0;
  const PointData& d = solver.pointData();
  for (std::uint32_t i = 0; i < d.size(); ++i)
    worst = std::max(worst, std::abs(glm::determinant(mfem::sim::core::deformationGradient(d, solver.position(), i)) - 1.0));
  constexpr double kRecovered = 0.1;  // REPORT section 4's criterion; measured 0.015 at 5 s
  EXPECT_LT(worst, kRecovered);
  EXPECT_EQ(solver.invertedTets(), 0u);
}
