// Tests src/render/preintegration.cpp: psi against its closed forms, the tables' orientation, the
// HAPT table against the segment integral it replaces.
#include "render/preintegration.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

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

// haptTable + sampleHaptTable (hapt.frag's lookup on the CPU) against integrateSegment of the
// linearly interpolated transfer function, the model the CPU ray caster renders: alpha exact, the
// mean colour interpolated in front, back and chord.
TEST(Preintegration, HaptTableReproducesTheSegmentIntegral) {
  constexpr int kPsiSize = 128, kSlices = 32;  // as the renderer (renderer_gpu.h)
  // Colour: measured worst 1.8e-4 for L <= 10 and 1.7e-3 up to kHaptChordMax = 100, where the psi
  // table's bilinear interpolation dominates (the former three-lookup shader, transfer function
  // exact and the same psi table: 7.8e-5 and 1.7e-3). Alpha: measured 4e-8 (float storage of a).
  constexpr double kColourTolerance = 5e-4, kLongColourTolerance = 3e-3, kAlphaTolerance = 1e-6;
  const std::vector<float> psiGamma = psiGammaTable(kPsiSize);
  double worstColour = 0.0, worstLongColour = 0.0, worstAlpha = 0.0;
  for (int p = 0; p < kTransferPresetCount; ++p) {
    const TransferFunction tf = preset(TransferPreset(p));
    const std::vector<glm::vec4> table = haptTable(tf, psiGamma, kPsiSize, kSlices);
    ASSERT_EQ(table.size(), std::size_t(kSlices) * TransferFunction::kSize * TransferFunction::kSize);
    for (int a = 0; a <= 40; ++a)
      for (int b = 0; b <= 40; ++b)
        for (double L : {0.0, 1e-4, 3e-3, 0.02, 0.1, 0.37, 1.0, 2.9, 6.1, 10.0, 37.0, 100.0}) {
          const double sf = a / 40.0 * 0.999 + 0.0003, sb = b / 40.0 * 0.997 + 0.001;  // off the texel centres
          const glm::dvec4 f(tf.sample(float(sf))), k(tf.sample(float(sb)));
          const glm::dvec4 expected = integrateSegment(glm::dvec3(f), glm::dvec3(k), f.a * L, k.a * L);
          const glm::dvec4 got = sampleHaptTable(table, kSlices, sf, sb, L);
          double colour = 0.0;
          for (int c = 0; c < 3; ++c) colour = std::max(colour, std::abs(got[c] - expected[c]));
          (L <= 10.0 ? worstColour : worstLongColour) = std::max(L <= 10.0 ? worstColour : worstLongColour, colour);
          worstAlpha = std::max(worstAlpha, std::abs(got.a - expected.a));
          ASSERT_NEAR(got.a, expected.a, kAlphaTolerance) << presetName(TransferPreset(p)) << " " << sf << " " << sb << " " << L;
          ASSERT_LT(colour, L <= 10.0 ? kColourTolerance : kLongColourTolerance)
              << presetName(TransferPreset(p)) << " s " << sf << " " << sb << " L " << L;
        }
  }
  std::printf("haptTable vs integrateSegment: worst colour %.2e (L <= 10), %.2e (10 < L <= 100), alpha %.2e\n",
              worstColour, worstLongColour, worstAlpha);
}

TEST(Preintegration, HaptTableLimitsAndOrientation) {
  constexpr int kPsiSize = 128, kSlices = 6, n = TransferFunction::kSize;
  TransferFunction tf;
  for (int i = 0; i < n; ++i) tf.table[i] = glm::vec4(i < n / 2 ? glm::vec3(1, 0, 0) : glm::vec3(0, 0, 1), i < n / 2 ? 0.0f : 1.0f);
  const std::vector<glm::vec4> t = haptTable(tf, psiGammaTable(kPsiSize), kPsiSize, kSlices);
  auto at = [&](int i, int j, int k) { return t[(std::size_t(k) * n + j) * n + i]; };
  // Slice 0 (L = 0): the thin-segment mean; transparent front (a = 0) and opaque back weigh the back 2:1.
  EXPECT_NEAR(at(0, n - 1, 0).b, 2.0 / 3.0, 1e-6);
  EXPECT_NEAR(at(0, n - 1, 0).r, 1.0 / 3.0, 1e-6);
  EXPECT_NEAR(at(0, n - 1, 0).a, 0.5f, 1e-7);   // mean extinction, the same in every slice
  EXPECT_NEAR(at(0, n - 1, 2).a, 0.5f, 1e-7);
  // Both ends transparent: the plain mean colour (never shown, alpha = 0), no NaN.
  EXPECT_EQ(at(0, 1, 1), glm::vec4(1, 0, 0, 0));
  // Other slices: the mean colour C / alpha of the segment integral with exact psi, to the psi
  // table's interpolation; x = front. A transparent red front before an opaque blue
  // back: the longer the segment, the nearer its front the light is absorbed, the redder it looks.
  for (int k = 1; k < kSlices; ++k) {
    const double L = haptSliceChord(k, kSlices);
    const glm::dvec4 exact = integrateSegment({1, 0, 0}, {0, 0, 1}, 0.0, L);
    EXPECT_NEAR(at(0, n - 1, k).r, exact.r / exact.a, 2e-3) << "slice " << k;
    EXPECT_NEAR(at(0, n - 1, k).b, exact.b / exact.a, 2e-3) << "slice " << k;
    if (k > 1) {
      EXPECT_GT(at(0, n - 1, k).r, at(0, n - 1, k - 1).r);
    }
  }
  EXPECT_DOUBLE_EQ(haptSliceChord(kSlices - 1, kSlices), kHaptChordMax);
  EXPECT_DOUBLE_EQ(haptChordCoordinate(haptSliceChord(2, kSlices)), 2.0 / (kSlices - 1));
  EXPECT_THROW(haptTable(tf, psiGammaTable(kPsiSize), kPsiSize + 1, kSlices), std::invalid_argument);
  EXPECT_THROW(haptTable(tf, psiGammaTable(kPsiSize), kPsiSize, 1), std::invalid_argument);
}
