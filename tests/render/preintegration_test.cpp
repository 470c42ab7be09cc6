// Tests src/render/preintegration.cpp: psi against its closed forms, the table's orientation.
#include "render/preintegration.h"

#include <gtest/gtest.h>

#include <cmath>

using namespace mfem::render;

TEST(Preintegration, EqualTausGiveTheExponentialMean) {
  constexpr double kTolerance = 1e-8;  // Simpson step scaled to the exponent (preintegration.cpp)
  for (double T : {1e-4, 0.01, 0.5, 1.0, 3.0, 10.0, 100.0, 1000.0})
    EXPECT_NEAR(psi(T, T), (1.0 - std::exp(-T)) / T, kTolerance) << "T = " << T;
}

TEST(Preintegration, ZeroFrontTauGivesTheErfForm) {
  // tau_f = 0: T(t) = exp(-tau_b t^2 / 2), so psi = sqrt(pi / (2 tau_b)) erf(sqrt(tau_b / 2)).
  constexpr double kTolerance = 1e-8;  // as above
  for (double tb : {1e-3, 0.1, 1.0, 4.0, 25.0, 400.0}) {
    const double expected = std::sqrt(M_PI / (2.0 * tb)) * std::erf(std::sqrt(tb / 2.0));
    EXPECT_NEAR(psi(0.0, tb), expected, kTolerance) << "tau_b = " << tb;
  }
}

TEST(Preintegration, LimitsAndAsymmetry) {
  EXPECT_DOUBLE_EQ(psi(0.0, 0.0), 1.0);
  EXPECT_EQ(psi(INFINITY, 1.0), 0.0);
  // Extinction concentrated at the front makes the segment more opaque early: smaller psi.
  EXPECT_LT(psi(5.0, 0.0), psi(0.0, 5.0));
  EXPECT_THROW(psi(-1.0, 0.0), std::invalid_argument);
}

TEST(Preintegration, ConstantColourSegmentIsColourTimesAlpha) {
  constexpr double kTolerance = 1e-12;  // algebraic identity C(1 - psi) + C(psi - zeta)
  const glm::dvec4 r = integrateSegment({0.2, 0.4, 0.8}, {0.2, 0.4, 0.8}, 1.5, 0.5);
  const double alpha = 1.0 - std::exp(-1.0);
  EXPECT_NEAR(r.a, alpha, kTolerance);
  EXPECT_NEAR(r.r, 0.2 * alpha, kTolerance);
  EXPECT_NEAR(r.b, 0.8 * alpha, kTolerance);
}

TEST(Preintegration, TableIsIndexedFrontAlongXBackAlongY) {
  constexpr int kSize = 16;
  constexpr double kTolerance = 1e-6;  // float storage of values in [0, 1]
  const std::vector<float> table = psiGammaTable(kSize);
  ASSERT_EQ(table.size(), std::size_t(kSize * kSize));
  for (int j = 0; j + 1 < kSize; ++j)
    for (int i = 0; i + 1 < kSize; ++i) {
      const double tf = tauOfGamma(double(i) / (kSize - 1)), tb = tauOfGamma(double(j) / (kSize - 1));
      ASSERT_NEAR(table[std::size_t(j * kSize + i)], psi(tf, tb), kTolerance) << i << "," << j;
    }
  // Orientation: entry 1 is (tau_f > 0, tau_b = 0), entry kSize is (0, tau_b > 0); extinction at
  // the front makes the ray darker sooner, so the first psi is the smaller one.
  EXPECT_LT(table[1], table[std::size_t(kSize)]);
  EXPECT_EQ(table[std::size_t(kSize * kSize - 1)], 0.0f);
  const double T = tauOfGamma(5.0 / (kSize - 1));
  EXPECT_NEAR(table[std::size_t(5 * kSize + 5)], (1.0 - std::exp(-T)) / T, kTolerance);
}
