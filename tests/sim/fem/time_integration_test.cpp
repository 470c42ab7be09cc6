// Tests src/sim/fem/time_integration.cpp: conservation laws, energy, damping and the cantilever's
// first bending frequency.
#include "sim/fem/corotated_fem.h"

#include "datasets.h"
#include "fem_test_meshes.h"

#include <Eigen/Geometry>
#include <gtest/gtest.h>

#include <cmath>

namespace mfem::fem {
namespace {

const glm::dvec3 kGravity(0.0, 0.0, -9.81);
const glm::dvec3 kNoGravity(0.0);

Vec3 linearMomentum(const CorotatedFem& f) {
  Vec3 p = Vec3::Zero();
  for (std::size_t i = 0; i < f.vertexCount(); ++i) p += f.lumpedMass()[i] * f.velocities().segment<3>(3 * i);
  return p;
}

Vec3 angularMomentum(const CorotatedFem& f) {
  Vec3 l = Vec3::Zero();
  for (std::size_t i = 0; i < f.vertexCount(); ++i) {
    l += f.lumpedMass()[i] * f.positions().segment<3>(3 * i).cross(f.velocities().segment<3>(3 * i));
  }
  return l;
}

double totalEnergy(const CorotatedFem& f) { return f.kineticEnergy() + f.elasticEnergy() + f.gravityPotential(); }

// A free (unconstrained, no gravity) soft box spinning at 2.3 rad/s, drifting, and vibrating.
CorotatedFem spinningBox(int stepIterations) {
  const mesh::TetMesh m = test::makeBoxMesh(6, 2, 2, {0.6, 0.2, 0.2});
  SolverOptions options;
  options.stepIterations = stepIterations;
  CorotatedFem fem(m, Material{.youngModulus = 1e6}, {}, kNoGravity, options);
  Eigen::VectorXd v(3 * fem.vertexCount());
  const Vec3 spin(0.5, 2.0, -1.0), centre(0.3, 0.1, 0.1);
  for (std::size_t i = 0; i < fem.vertexCount(); ++i) {
    const Vec3 x = fem.restPositions().segment<3>(3 * i);
    const Vec3 wobble(std::sin(7.0 * x.x()), 10.0 * x.y() * x.z(), std::cos(5.0 * x.x()));
    v.segment<3>(3 * i) = spin.cross(x - centre) + Vec3(0.1, 0.0, 0.0) + 0.5 * wobble;
  }
  fem.setVelocities(v);
  return fem;
}

struct Drift {
  double momentum = 0.0;  // max |p - p0| / |p0|
  double angular = 0.0;   // max |L - L0| / |L0|
  double energy = 0.0;    // max |E - E0| / E0
};

Drift runFree(CorotatedFem fem, Integrator integrator, double dt, int steps) {
  const Vec3 p0 = linearMomentum(fem), l0 = angularMomentum(fem);
  const double e0 = totalEnergy(fem);
  Drift d;
  for (int s = 0; s < steps; ++s) {
    fem.step(dt, integrator);
    d.momentum = std::max(d.momentum, (linearMomentum(fem) - p0).norm() / p0.norm());
    d.angular = std::max(d.angular, (angularMomentum(fem) - l0).norm() / l0.norm());
    d.energy = std::max(d.energy, std::abs(totalEnergy(fem) - e0) / e0);
  }
  return d;
}

TEST(TimeIntegration, FreeBodyConservesLinearMomentum) {
  // Warped stiffness keeps the translation null space, so only the CG residual (1e-8 |rhs| per step)
  // can carry a net force: measured ~1.5e-9 over 200 steps.
  constexpr double kRelTol = 1e-7;
  for (Integrator integrator : {Integrator::BackwardEuler, Integrator::Newmark}) {
    EXPECT_LT(runFree(spinningBox(1), integrator, 1e-3, 200).momentum, kRelTol);
  }
}

TEST(TimeIntegration, FreeBodyAngularMomentumStaysNearlyConserved) {
  // Neither scheme conserves L exactly: the lagged rotations (one solve) and backward Euler's
  // x_{n+1} = x_n + dt v_{n+1} both leak. Measured over 200 steps of 1 ms (0.46 rad of spin):
  // Euler 2e-4, Newmark one solve 2e-3, Newmark iterated 4e-5.
  constexpr double kOneSolveTol = 1e-2;   // 5x the worst measured drift
  constexpr double kIteratedTol = 1e-3;   // iterated Newmark is the trapezoidal rule on the exact forces
  EXPECT_LT(runFree(spinningBox(1), Integrator::BackwardEuler, 1e-3, 200).angular, kOneSolveTol);
  EXPECT_LT(runFree(spinningBox(1), Integrator::Newmark, 1e-3, 200).angular, kOneSolveTol);
  EXPECT_LT(runFree(spinningBox(10), Integrator::Newmark, 1e-3, 200).angular, kIteratedTol);
}

TEST(TimeIntegration, IteratedNewmarkKeepsSpinningBodyEnergyAtLargeSteps) {
  // dt = 1/60 (0.04 rad of spin per step). A single lagged-rotation solve per step gains energy
  // without bound here (measured: blow-up within 200 steps); re-rotating until converged keeps the
  // energy within 2.4% (a bounded oscillation; 0.2% off at the end) and L within 1.2% (measured).
  constexpr double kEnergyTol = 0.05;
  constexpr double kAngularTol = 0.05;
  const Drift d = runFree(spinningBox(10), Integrator::Newmark, 1.0 / 60.0, 200);
  EXPECT_LT(d.energy, kEnergyTol);
  EXPECT_LT(d.angular, kAngularTol);
}

TEST(TimeIntegration, UndampedNewmarkConservesCantileverEnergy) {
  const mesh::TetMesh m = test::makeBoxMesh(10, 1, 1, {1.0, 0.1, 0.1});
  CorotatedFem fem(m, Material{}, test::verticesAtXZero(m), kGravity);
  const double e0 = totalEnergy(fem);
  double maxDrift = 0.0, maxElastic = 0.0;
  for (int s = 0; s < 500; ++s) {
    fem.step(1e-3, Integrator::Newmark);
    maxDrift = std::max(maxDrift, std::abs(totalEnergy(fem) - e0));
    maxElastic = std::max(maxElastic, fem.elasticEnergy());
  }
  ASSERT_GT(maxElastic, 0.0);
  // Average acceleration conserves a linear system's energy exactly; the small rotations (~1e-2 rad)
  // and CG tolerance leave a drift measured at ~5e-5 of the peak elastic energy.
  constexpr double kRelTol = 1e-3;
  EXPECT_LT(maxDrift, kRelTol * maxElastic);
}

// Tip u_z every step of a cantilever released from rest under gravity.
std::vector<double> tipHistory(CorotatedFem& fem, std::uint32_t tip, Integrator integrator, double dt, int steps) {
  std::vector<double> uz;
  for (int s = 0; s < steps; ++s) {
    fem.step(dt, integrator);
    uz.push_back(fem.displacement(tip).z);
  }
  return uz;
}

TEST(TimeIntegration, BackwardEulerLargeStepDampsToStatic) {
  const mesh::TetMesh m = test::makeBoxMesh(10, 1, 1, {1.0, 0.1, 0.1});
  const std::uint32_t tip = static_cast<std::uint32_t>(m.position.size() - 1);
  CorotatedFem statics(m, Material{}, test::verticesAtXZero(m), kGravity);
  statics.solveStatic();
  CorotatedFem fem(m, Material{}, test::verticesAtXZero(m), kGravity);
  const std::vector<double> uz = tipHistory(fem, tip, Integrator::BackwardEuler, 1.0 / 60.0, 120);
  // REFERENCE.md: implicit Euler at 1/60 "damps straight to static"; after 2 s (about 20 periods)
  // the tip must sit at the static sag; 1% covers the leftover oscillation.
  constexpr double kRelTol = 0.01;
  EXPECT_NEAR(uz.back(), statics.displacement(tip).z, kRelTol * std::abs(statics.displacement(tip).z));
}

// Upward and downward crossings of u(t) = level, linearly interpolated, in seconds.
std::vector<double> crossings(const std::vector<double>& u, double level, double dt) {
  std::vector<double> t;
  for (std::size_t s = 1; s < u.size(); ++s) {
    const double a = u[s - 1] - level, b = u[s] - level;
    if ((a < 0.0) != (b < 0.0)) t.push_back(dt * (double(s) + a / (a - b)));
  }
  return t;
}

TEST(TimeIntegration, RayleighMassDampingRemovesExactlyItsWork) {
  // C = alpha M: the trapezoidal rule's discrete energy balance is
  // E_{n+1} - E_n = -dt alpha sum m |(v_n + v_{n+1}) / 2|^2, so E plus the accumulated damping work
  // must stay at E_0 as tightly as the undamped energy does.
  const mesh::TetMesh m = test::makeBoxMesh(10, 1, 1, {1.0, 0.1, 0.1});
  constexpr double kAlpha = 2.0, kDt = 1e-3;
  CorotatedFem fem(m, Material{.rayleighMass = kAlpha}, test::verticesAtXZero(m), kGravity);
  const double e0 = totalEnergy(fem);
  double work = 0.0, maxDrift = 0.0, maxElastic = 0.0;
  for (int s = 0; s < 500; ++s) {
    const Eigen::VectorXd v0 = fem.velocities();
    fem.step(kDt, Integrator::Newmark);
    const Eigen::VectorXd mid = 0.5 * (v0 + fem.velocities());
    for (std::size_t i = 0; i < fem.vertexCount(); ++i) {
      work += kDt * kAlpha * fem.lumpedMass()[i] * mid.segment<3>(3 * i).squaredNorm();
    }
    maxDrift = std::max(maxDrift, std::abs(totalEnergy(fem) + work - e0));
    maxElastic = std::max(maxElastic, fem.elasticEnergy());
  }
  ASSERT_GT(work, 0.1 * maxElastic) << "damping must remove a sizeable share of the energy";
  constexpr double kRelTol = 1e-3;  // as in the undamped test: small rotations + CG tolerance
  EXPECT_LT(maxDrift, kRelTol * maxElastic);
}

TEST(TimeIntegration, B20FirstBendingFrequencyMatchesStiffnessExpectation) {
  MFEM_REQUIRE_SHARED("beam_benchmark/b20.node", node);
  const test::Beam beam = test::loadBeam(node);
  CorotatedFem statics(beam.mesh, Material{}, beam.fixed, kGravity);
  ASSERT_TRUE(statics.solveStatic().converged);
  // Rayleigh quotient with the static gravity shape u (K u = M g): w^2 = sum m g.u / sum m |u|^2.
  double work = 0.0, inertia = 0.0;
  for (std::size_t i = 0; i < statics.vertexCount(); ++i) {
    const glm::dvec3 u = statics.displacement(i);
    work += statics.lumpedMass()[i] * -kGravity.z * -u.z;
    inertia += statics.lumpedMass()[i] * glm::dot(u, u);
  }
  const double rayleigh = std::sqrt(work / inertia) / (2.0 * M_PI);
  // Same shape as Euler-Bernoulli => f scales as 1/sqrt(sag): 5.108 Hz sqrt(14.715 mm / sag).
  const double sag = -statics.displacement(beam.tip).z;
  const double scaledBernoulli = 5.108 * std::sqrt(14.715e-3 / sag);

  CorotatedFem fem(beam.mesh, Material{}, beam.fixed, kGravity);
  constexpr double kDt = 1e-3;  // w dt = 0.046: Newmark's period error (w dt)^2 / 12 ~ 2e-4
  const std::vector<double> t = crossings(tipHistory(fem, beam.tip, Integrator::Newmark, kDt, 1000),
                                          statics.displacement(beam.tip).z, kDt);
  ASSERT_GE(t.size(), 10u) << "expected ~14 crossings of the static sag in 1 s";
  const double measured = double(t.size() - 1) / (2.0 * (t.back() - t.front()));
  // The Rayleigh quotient of the static shape overestimates f1 by ~0.4% for a uniform cantilever
  // (measured: 7.210 Hz vs Rayleigh 7.246 Hz and scaled Euler-Bernoulli 7.247 Hz).
  constexpr double kRelTol = 0.02;
  EXPECT_NEAR(measured, rayleigh, kRelTol * rayleigh);
  EXPECT_NEAR(measured, scaledBernoulli, kRelTol * scaledBernoulli);
}

}  // namespace
}  // namespace mfem::fem
