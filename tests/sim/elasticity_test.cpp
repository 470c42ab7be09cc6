#include "sim/cpu/elasticity.h"

#include <gtest/gtest.h>

#include <cmath>

using namespace mfem::sim;
using namespace mfem::sim::cpu;

namespace {

Mat3 rotation(Vec3 axis, Real angle) {
  axis = glm::normalize(axis);
  const Real c = std::cos(angle), s = std::sin(angle);
  const Mat3 K(Vec3(0, axis.z, -axis.y), Vec3(-axis.z, 0, axis.x), Vec3(axis.y, -axis.x, 0));
  return Mat3(1.0) + s * K + (1 - c) * K * K;
}

Real maxAbs(const Mat3& m) {
  Real r = 0.0;
  for (int c = 0; c < 3; ++c)
    for (int k = 0; k < 3; ++k) r = std::max(r, std::abs(m[c][k]));
  return r;
}

}  // namespace

TEST(Elasticity, KernelsPositiveInsideAndZeroAtSupport) {
  for (Kernel k : {Kernel::Normal, Kernel::Spiky, Kernel::Blobby}) {
    for (Real s = 0.0; s < 0.999; s += 0.01) EXPECT_GT(kernelWeight(k, s, 1.0), 0.0) << "s=" << s;
    EXPECT_EQ(kernelWeight(k, 1.0, 1.0), 0.0);
    EXPECT_EQ(kernelWeight(k, 1.5, 1.0), 0.0);
    // Continuity at the support: the kernel must fade to zero, not jump.
    constexpr Real kEdgeContinuity = 1e-4;  // blobby's slope at s = 1 is -8 e^-4 = -0.15, the others' 0
    EXPECT_LT(kernelWeight(k, 1.0 - 1e-4, 1.0), kEdgeContinuity);
  }
  EXPECT_DOUBLE_EQ(kernelPoly6(0.5), std::pow(0.75, 3));
  EXPECT_DOUBLE_EQ(kernelSpiky(0.5), 0.125);
  EXPECT_DOUBLE_EQ(kernelBlobby(0.5), std::exp(-1.0) - std::exp(-4.0));
}

TEST(Elasticity, KernelNormalisationMatchesPoly6ClosedForm) {
  // Müller et al. 2003: poly6 normalised is 315 / (64 pi h^9) (h^2 - r^2)^3 = 315/(64 pi h^3) W(s).
  constexpr Real kQuadrature = 1e-9;  // Simpson with 2000 intervals on a degree-8 polynomial
  const Real h = 0.3;
  EXPECT_NEAR(kernelNormalisation(Kernel::Normal, h) / (315.0 / (64.0 * M_PI * h * h * h)), 1.0, kQuadrature);
  // Spiky: 15 / (pi h^3).
  EXPECT_NEAR(kernelNormalisation(Kernel::Spiky, h) / (15.0 / (M_PI * h * h * h)), 1.0, kQuadrature);
}

TEST(Elasticity, RigidRotationGivesZeroStrainAndForce) {
  const Mat3 R = rotation({1, 2, 3}, M_PI / 2);
  constexpr Real kRoundOff = 1e-14;  // E = 1/2 (R^T R - I) is a few ulps of 1
  EXPECT_LT(maxAbs(greenStrain(R)), kRoundOff);
  const Mat3 S = hookeStress(greenStrain(R), 1e6, 1e6);
  EXPECT_LT(maxAbs(S), kRoundOff * 4e6);
  EXPECT_LT(maxAbs(forceMatrix(R, S, 1e-3, 1e5)), kRoundOff * 1e4);
}

TEST(Elasticity, CofactorIsDetTimesInverseTranspose) {
  const Mat3 F(Vec3(1.1, 0.2, -0.1), Vec3(0.05, 0.9, 0.3), Vec3(-0.2, 0.1, 1.3));
  constexpr Real kRoundOff = 1e-13;  // inverse of a well-conditioned 3x3
  EXPECT_LT(maxAbs(cofactor(F) - glm::determinant(F) * glm::transpose(glm::inverse(F))), kRoundOff);
}

TEST(Elasticity, HookeStressIsIsotropic) {
  // Uniaxial stretch along a rotated axis: S' = R S R^T, so invariants (von Mises, trace) agree.
  const Mat3 Fx(Vec3(1.05, 0, 0), Vec3(0, 1, 0), Vec3(0, 0, 1));
  const Mat3 R = rotation({0.3, -1.0, 0.7}, 1.1);
  const Mat3 Fr = R * Fx * glm::transpose(R);
  const Real lambda = 3e5, mu = 1e5;
  const Mat3 Sx = hookeStress(greenStrain(Fx), lambda, mu), Sr = hookeStress(greenStrain(Fr), lambda, mu);
  constexpr Real kRelative = 1e-12;  // a rotation and back in double
  EXPECT_NEAR(vonMises(Sr), vonMises(Sx), kRelative * vonMises(Sx));
  EXPECT_LT(maxAbs(Sr - R * Sx * glm::transpose(R)), kRelative * maxAbs(Sx));
}

TEST(Elasticity, StrainEnergyDensityMatchesUniaxialClosedForm) {
  const Real eps = 0.01, lambda = 2e5, mu = 1e5, kv = 3e4;
  const Mat3 F(Vec3(1 + eps, 0, 0), Vec3(0, 1, 0), Vec3(0, 0, 1));
  const Real Exx = 0.5 * ((1 + eps) * (1 + eps) - 1);
  const Real expected = mu * Exx * Exx + 0.5 * lambda * Exx * Exx + 0.5 * kv * eps * eps;
  constexpr Real kRelative = 1e-12;  // a handful of flops
  EXPECT_NEAR(strainEnergyDensity(F, greenStrain(F), lambda, mu, kv), expected, kRelative * expected);
}

TEST(Elasticity, ForceMatrixIsMinusVolumeTimesEnergyGradient) {
  // G = -V dPsi/dF: check by central differences of the energy density.
  const Mat3 F(Vec3(1.1, 0.2, -0.1), Vec3(0.05, 0.9, 0.3), Vec3(-0.2, 0.1, 1.3));
  const Real lambda = 2e5, mu = 1e5, kv = 5e4, V = 2.0;
  const Mat3 G = forceMatrix(F, hookeStress(greenStrain(F), lambda, mu), V, kv);
  constexpr Real kStep = 1e-6;
  constexpr Real kFiniteDifference = 1e-6;  // O(step^2) truncation, relative to |G|
  for (int c = 0; c < 3; ++c)
    for (int r = 0; r < 3; ++r) {
      Mat3 Fp = F, Fm = F;
      Fp[c][r] += kStep;
      Fm[c][r] -= kStep;
      const Real dPsi = (strainEnergyDensity(Fp, greenStrain(Fp), lambda, mu, kv) -
                         strainEnergyDensity(Fm, greenStrain(Fm), lambda, mu, kv)) / (2 * kStep);
      EXPECT_NEAR(G[c][r], -V * dPsi, kFiniteDifference * maxAbs(G)) << c << "," << r;
    }
}

TEST(Elasticity, EquivalentStretchOfRotatedStretchesAndCompressions) {
  constexpr Real kRounding = 1e-12;  // closed-form eigenvalues in double
  EXPECT_NEAR(equivalentStretch(Mat3(1.0)), 1.0, kRounding);
  const Mat3 R = rotation(Vec3(1, 2, 3), 0.7), Q = rotation(Vec3(-2, 1, 0.5), 1.9);
  EXPECT_NEAR(equivalentStretch(R), 1.0, kRounding);
  const Mat3 D(Vec3(0.5, 0, 0), Vec3(0, 2.0, 0), Vec3(0, 0, 1.2));
  // singular values 0.5, 2, 1.2: |2^2 - 1| = 3 beats |0.5^2 - 1| = 0.75, so the largest stretch, 2
  EXPECT_NEAR(equivalentStretch(R * D * glm::transpose(Q)), 2.0, kRounding);
  const Mat3 repeated(Vec3(1.5, 0, 0), Vec3(0, 1.5, 0), Vec3(0, 0, 0.9));
  constexpr Real kRepeated = 1e-8;  // acos near a repeated eigenvalue keeps half the digits
  EXPECT_NEAR(equivalentStretch(Q * repeated), 1.5, kRepeated);
  const Mat3 inverted(Vec3(-3.0, 0, 0), Vec3(0, 1, 0), Vec3(0, 0, 1));  // det < 0: still a stretch of 3
  EXPECT_NEAR(equivalentStretch(inverted), 3.0, kRounding);
  // Compression: singular values 0.3, 1, 1.1 -> |0.09 - 1| = 0.91 beats |1.21 - 1| = 0.21.
  const Mat3 squeezed(Vec3(0.3, 0, 0), Vec3(0, 1, 0), Vec3(0, 0, 1.1));
  EXPECT_NEAR(equivalentStretch(R * squeezed * Q), std::sqrt(1.91), kRounding);
  EXPECT_NEAR(equivalentStretch(Mat3(0.0)), std::sqrt(2.0), kRounding);  // collapsed to a point
}
