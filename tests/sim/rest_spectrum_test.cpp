// The spectral substep rule's estimate (sim/core/rest_spectrum.h): Lanczos against a dense
// eigen-solve of the same stiffness, the exact E / density scaling of the cache, and the leap-frog
// limit it predicts against an undamped run just below and above it.
#include "sim/core/rest_spectrum.h"

#include "sim/cpu/cpu_solver.h"
#include "sim/core/point_response.h"

#include "lattice.h"

#include <Eigen/Eigenvalues>
#include <gtest/gtest.h>

#include <cmath>

using namespace mfem::sim;
using namespace mfem::sim::cpu;

namespace {

Material tissue() { return {1e5, 0.3, 1000.0, 0.0, 0.0}; }

// lambda_max of M^-1/2 K M^-1/2, K assembled column by column by central differences of the forces
// about `at` (the rest positions when empty).
double denseOmegaSquared(const PointData& d, const Material& m, const std::vector<Vec3>& at = {}) {
  const std::size_t n = d.size();
  const std::vector<Vec3>& about = at.empty() ? d.restPosition : at;
  Eigen::MatrixXd K(3 * n, 3 * n);
  const double e = 1e-6 * d.meanEdge;
  for (std::size_t c = 0; c < 3 * n; ++c) {
    std::vector<Vec3> plus = about, minus = about;
    plus[c / 3][int(c % 3)] += e;
    minus[c / 3][int(c % 3)] -= e;
    const std::vector<Vec3> fp = internalForces(d, plus, m), fm = internalForces(d, minus, m);
    for (std::size_t r = 0; r < 3 * n; ++r)
      K(Eigen::Index(r), Eigen::Index(c)) =
          (fm[r / 3][int(r % 3)] - fp[r / 3][int(r % 3)]) / (2 * e) / std::sqrt(d.mass[r / 3] * d.mass[c / 3]);
  }
  const Eigen::MatrixXd symmetric = 0.5 * (K + K.transpose());
  return Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd>(symmetric, Eigen::EigenvaluesOnly).eigenvalues().maxCoeff();
}

}  // namespace

TEST(RestSpectrum, LanczosBracketsTheDenseLargestEigenvalue) {
  for (const Kernel kernel : {Kernel::Normal, Kernel::Spiky}) {
    Material m = tissue();
    m.kv = kernel == Kernel::Spiky ? 1e6 : 0.0;  // the volume term is part of K too
    const PointData d = initPointData(mfem::test::beamMesh(), kernel, 2.0, m.density);
    const double exact = denseOmegaSquared(d, m);
    const SpectrumEstimate est = estimateRestSpectrum(d, m);
    constexpr double kRitzRelative = 1e-2;  // 60 Krylov steps on 528 unknowns: the top Ritz value converged
    EXPECT_LE(est.ritz, exact * (1 + 1e-9)) << "a Ritz value lies inside the spectrum";
    EXPECT_GT(est.ritz, exact * (1 - kRitzRelative));
    EXPECT_GE(est.omegaSquared, exact * (1 - 1e-9)) << "the residual bound makes it an upper estimate";
    constexpr double kUpperRelative = 0.05;  // and not a loose one
    EXPECT_LT(est.omegaSquared, exact * (1 + kUpperRelative));
  }
}

TEST(RestSpectrum, StateEstimateBracketsTheDenseLargestEigenvalueOfTheState) {
  // The same Lanczos linearised about a stretched and bent beam (StVK stiffens under stretch): it
  // brackets the dense lambda_max of K there, and that lies well above the rest value, so an
  // estimate that ignored the state would fail both.
  const Material m = tissue();
  const PointData d = initPointData(mfem::test::beamMesh(), Kernel::Normal, 2.0, m.density);
  std::vector<Vec3> x = d.restPosition;
  for (Vec3& p : x) p = Vec3(1.3 * p.x, p.y + 0.05 * p.x * p.x, p.z);
  const double exact = denseOmegaSquared(d, m, x), rest = denseOmegaSquared(d, m);
  ASSERT_GT(exact, 1.2 * rest) << "the stretch should stiffen the top mode";
  const SpectrumEstimate est = estimateSpectrum(d, m, x);
  constexpr double kRitzRelative = 1e-2;  // as at rest
  EXPECT_LE(est.ritz, exact * (1 + 1e-9));
  EXPECT_GT(est.ritz, exact * (1 - kRitzRelative));
  EXPECT_GE(est.omegaSquared, exact * (1 - 1e-9));
  EXPECT_EQ(estimateSpectrum(d, m, d.restPosition).omegaSquared, estimateRestSpectrum(d, m).omegaSquared);
  EXPECT_THROW(estimateSpectrum(d, m, std::vector<Vec3>(3)), std::invalid_argument);
}

TEST(RestSpectrum, CacheScalesWithEAndDensityAndReestimatesForNu) {
  const PointData d = initPointData(mfem::test::beamMesh(), Kernel::Normal, 2.0, 1000.0);
  RestSpectrum cache;
  Material m = tissue();
  const double base = cache.omegaSquared(d, m);
  m.E *= 4.0;
  constexpr double kRelative = 1e-12;  // the scaling is exact arithmetic on one estimate
  EXPECT_NEAR(cache.omegaSquared(d, m), 4.0 * base, kRelative * base);
  m.density *= 2.0;  // the cache scales; a solver also rescales its masses, which is the same thing
  EXPECT_NEAR(cache.omegaSquared(d, m), 2.0 * base, kRelative * base);
  m = tissue();
  m.nu = 0.45;  // a stiffer bulk: K changes shape, so it is estimated again, and it is larger
  const double fresh = estimateRestSpectrum(d, m).omegaSquared;
  EXPECT_EQ(cache.omegaSquared(d, m), fresh);
  EXPECT_GT(fresh, base);
}

TEST(RestSpectrum, PredictedLimitSeparatesStableFromUnstableSteps) {
  // Undamped, unconstrained, from a small random displacement that excites every mode: at 0.95 of
  // the predicted limit 2 / omega_max the energy stays bounded; at 1.1 of it the top mode grows.
  Settings s;
  s.material = tissue();
  s.gravity = Vec3(0.0);
  s.spectralSafety = 1.0;
  CpuSolver solver(mfem::test::beamMesh(), s);
  const double limit = solver.stableDt();
  const auto energyAfter = [&](double dt, int steps) {
    solver.reset();
    std::vector<Vec3> x = solver.position();
    for (std::size_t i = 0; i < x.size(); ++i)
      x[i] += 1e-4 * solver.pointData().meanEdge * Vec3(std::sin(7.0 * i), std::cos(11.0 * i), std::sin(13.0 * i));
    solver.setState(x, std::vector<Vec3>(x.size(), Vec3(0.0)));
    const double e0 = solver.elasticEnergy();
    for (int k = 0; k < steps; ++k) solver.substep(dt);
    return (solver.kineticEnergy() + solver.elasticEnergy()) / e0;
  };
  constexpr double kBounded = 2.0;  // leap-frog's energy oscillates but stays near its start
  EXPECT_LT(energyAfter(0.95 * limit, 2000), kBounded);
  EXPECT_FALSE(energyAfter(1.1 * limit, 2000) < 1e3) << "above the limit the energy grows (or overflows)";
}
