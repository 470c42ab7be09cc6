#include "sim/core/elasticity.h"

#include <Eigen/Dense>
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <random>

using namespace mfem::sim;
using namespace mfem::sim::core;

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
  EXPECT_LT(maxAbs(forceMatrix(R, R * S, 1e-3, 1e5)), kRoundOff * 1e4);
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
  EXPECT_NEAR(stvkEnergyDensity(greenStrain(F), lambda, mu) + volumeEnergyDensity(F, kv), expected, kRelative * expected);
}

TEST(Elasticity, ForceMatrixIsMinusVolumeTimesEnergyGradient) {
  // G = -V dPsi/dF: check by central differences of the energy density.
  const Mat3 F(Vec3(1.1, 0.2, -0.1), Vec3(0.05, 0.9, 0.3), Vec3(-0.2, 0.1, 1.3));
  const Real lambda = 2e5, mu = 1e5, kv = 5e4, V = 2.0;
  const Mat3 G = forceMatrix(F, F * hookeStress(greenStrain(F), lambda, mu), V, kv);
  const auto psi = [&](const Mat3& A) { return stvkEnergyDensity(greenStrain(A), lambda, mu) + volumeEnergyDensity(A, kv); };
  constexpr Real kStep = 1e-6;
  constexpr Real kFiniteDifference = 1e-6;  // O(step^2) truncation, relative to |G|
  for (int c = 0; c < 3; ++c)
    for (int r = 0; r < 3; ++r) {
      Mat3 Fp = F, Fm = F;
      Fp[c][r] += kStep;
      Fm[c][r] -= kStep;
      const Real dPsi = (psi(Fp) - psi(Fm)) / (2 * kStep);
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

// ---- The material models (MaterialModel): each one's P(F) through pointResponse ----

namespace {

constexpr MaterialModel kModels[] = {MaterialModel::StVK, MaterialModel::NeoHookean, MaterialModel::Corotated};
const char* modelName(MaterialModel m) {
  return m == MaterialModel::StVK ? "stvk" : m == MaterialModel::NeoHookean ? "neohookean" : "corotated";
}

// The proper rotation maximising tr(R^T F) from Eigen's SVD: U diag(1, 1, det(U V^T)) V^T.
Mat3 svdRotation(const Mat3& F) {
  Eigen::Matrix3d A;
  for (int c = 0; c < 3; ++c)
    for (int r = 0; r < 3; ++r) A(r, c) = F[c][r];
  Eigen::JacobiSVD<Eigen::Matrix3d> svd(A, Eigen::ComputeFullU | Eigen::ComputeFullV);
  Eigen::Matrix3d D = Eigen::Matrix3d::Identity();
  D(2, 2) = (svd.matrixU() * svd.matrixV().transpose()).determinant() < 0 ? -1.0 : 1.0;
  const Eigen::Matrix3d R = svd.matrixU() * D * svd.matrixV().transpose();
  Mat3 out;
  for (int c = 0; c < 3; ++c)
    for (int r = 0; r < 3; ++r) out[c][r] = R(r, c);
  return out;
}

constexpr Real kLambda = 3e5, kMu = 1e5, kVolume = 2.0;

}  // namespace

TEST(ModelResponse, RestIsStressFreeAndEnergyFree) {
  for (MaterialModel m : kModels) {
    const PointResponse r = pointResponse(Mat3(1.0), kVolume, m, kLambda, kMu, 5e4);
    constexpr Real kRoundOff = 1e-9;  // N m, of a stress scale mu V = 2e5
    EXPECT_LT(maxAbs(r.forceMatrix), kRoundOff) << modelName(m);
    EXPECT_LT(std::abs(r.energyDensity), kRoundOff) << modelName(m);
    EXPECT_LT(r.vonMises, kRoundOff) << modelName(m);
  }
}

TEST(ModelResponse, RigidRotationsGiveNoForceUpToHalfTurns) {
  for (MaterialModel m : kModels)
    for (Real angle : {0.3, M_PI / 2, 3.0, M_PI - 1e-6, M_PI}) {
      const Mat3 R = rotation({1, 2, 3}, angle);
      const PointResponse r = pointResponse(R, kVolume, m, kLambda, kMu, 5e4);
      constexpr Real kRoundOff = 1e-8;  // N m against mu V = 2e5: ~1e-14 relative
      EXPECT_LT(maxAbs(r.forceMatrix), kRoundOff) << modelName(m) << " angle " << angle;
      EXPECT_LT(std::abs(r.energyDensity), kRoundOff) << modelName(m) << " angle " << angle;
    }
}

TEST(ModelResponse, ForceMatrixIsMinusVolumeTimesEnergyGradient) {
  // G = -V dpsi/dF by central differences, for a generic F and (models that allow it) an inverted one.
  const Mat3 generic(Vec3(1.1, 0.2, -0.1), Vec3(0.05, 0.9, 0.3), Vec3(-0.2, 0.1, 1.3));
  const Mat3 inverted = generic * Mat3(Vec3(1, 0, 0), Vec3(0, 1, 0), Vec3(0, 0, -0.4));
  const Real kv = 5e4;
  for (MaterialModel m : kModels)
    for (const Mat3& F : {generic, inverted}) {
      const Mat3 G = pointResponse(F, kVolume, m, kLambda, kMu, kv).forceMatrix;
      constexpr Real kStep = 1e-6;
      constexpr Real kFiniteDifference = 1e-6;  // O(step^2) truncation and round-off, relative to |G|
      for (int c = 0; c < 3; ++c)
        for (int r = 0; r < 3; ++r) {
          Mat3 Fp = F, Fm = F;
          Fp[c][r] += kStep;
          Fm[c][r] -= kStep;
          const Real dPsi = (pointResponse(Fp, kVolume, m, kLambda, kMu, kv).energyDensity -
                             pointResponse(Fm, kVolume, m, kLambda, kMu, kv).energyDensity) / (2 * kStep);
          EXPECT_NEAR(G[c][r], -kVolume * dPsi, kFiniteDifference * maxAbs(G)) << modelName(m) << " " << c << "," << r;
        }
    }
}

TEST(ModelResponse, AllModelsShareTheRestTangent) {
  // At F = I + eps H the three P(F) agree to O(eps^2): the same Lamé tangent lambda tr(H) I + mu (H + H^T).
  const Mat3 H(Vec3(0.3, -0.5, 0.2), Vec3(0.7, -0.1, 0.4), Vec3(-0.6, 0.25, 0.9));
  const Real eps = 1e-6;
  const Mat3 expected = kLambda * (H[0][0] + H[1][1] + H[2][2]) * Mat3(1.0) + kMu * (H + glm::transpose(H));
  for (MaterialModel m : kModels) {
    const Mat3 P = -pointResponse(Mat3(1.0) + eps * H, 1.0, m, kLambda, kMu, 0.0).forceMatrix / eps;
    constexpr Real kLinear = 1e-5;  // O(eps) of the quadratic terms, relative to |P / eps|
    EXPECT_LT(maxAbs(P - expected), kLinear * maxAbs(expected)) << modelName(m);
  }
}

TEST(ModelResponse, InvertedPointIsPushedBackExceptByStvk) {
  // F = diag(1, 1, -0.3): the neighbourhood is flipped through itself along z. Restoring means a
  // force that raises F_zz back toward +1, i.e. dpsi/dF_zz = P_zz < 0. StVK's energy only sees
  // F^T F, so it pushes on toward the mirror image F_zz = -1 (kv = 0: the volume term would help it).
  const Mat3 F(Vec3(1, 0, 0), Vec3(0, 1, 0), Vec3(0, 0, -0.3));
  for (MaterialModel m : kModels) {
    const PointResponse r = pointResponse(F, 1.0, m, kLambda, kMu, 0.0);
    const Real Pzz = -r.forceMatrix[2][2];
    EXPECT_TRUE(std::isfinite(r.energyDensity) && r.energyDensity > 0.0) << modelName(m);
    if (m == MaterialModel::StVK) EXPECT_GT(Pzz, 0.0) << "StVK should not restore";
    else EXPECT_LT(Pzz, 0.0) << modelName(m) << " should restore";
  }
}

TEST(Elasticity, PolarRotationMatchesSvd) {
  // Random F = U diag(s) V^T with singular values in [0.3, 3], 1/4 of them inverted, plus near-rest and
  // rotated-by-a-half-turn ones: the squarings against Eigen's SVD.
  std::mt19937 rng(11);
  std::uniform_real_distribution<Real> u(-1.0, 1.0), logS(std::log(0.3), std::log(3.0));
  Real worst = 0.0, worstInverted = 0.0;
  for (int k = 0; k < 2000; ++k) {
    const Mat3 U = rotation({u(rng), u(rng), u(rng)}, 3.2 * u(rng)), V = rotation({u(rng), u(rng), u(rng)}, 3.2 * u(rng));
    Vec3 s(std::exp(logS(rng)), std::exp(logS(rng)), std::exp(logS(rng)));
    if (k % 7 == 0) s = Vec3(1.0) + 1e-3 * Vec3(u(rng), u(rng), u(rng));
    if (k % 4 == 0) {
      // Inverted: the sign fix flips the smallest singular value, and R is unique only when the
      // middle one exceeds it; keep a gap of 5 % of the largest (below it SVD's R is as uncertain).
      const Vec3 a = glm::abs(s);
      const Real lo = std::min({a.x, a.y, a.z}), hi = std::max({a.x, a.y, a.z}), mid = a.x + a.y + a.z - lo - hi;
      if (mid - lo < 0.05 * hi) continue;
      s.z = -s.z;
    }
    const Mat3 F = U * Mat3(Vec3(s.x, 0, 0), Vec3(0, s.y, 0), Vec3(0, 0, s.z)) * glm::transpose(V);
    const Mat3 R = polarRotation(F);
    Real& w = s.z < 0.0 ? worstInverted : worst;
    w = std::max(w, maxAbs(R - svdRotation(F)));
    EXPECT_NEAR(glm::determinant(R), 1.0, 1e-12);
  }
  // det F > 0: the leading eigenvalue's gap 2 (s_2 + s_3) is wide, the squarings reach round-off.
  // det F < 0: the gap is 2 (s_mid - s_min), down to 10 % of s_max here, ratio ~0.95, and 8
  // squarings leave ~1e-7 (the sign-fixed R itself moves by O(1) as that gap closes).
  constexpr Real kAccuracy = 1e-12, kAccuracyInverted = 1e-6;
  EXPECT_LT(worst, kAccuracy);
  EXPECT_LT(worstInverted, kAccuracyInverted);
  RecordProperty("worstRotationError", std::to_string(worst));
  RecordProperty("worstRotationErrorInverted", std::to_string(worstInverted));
  std::printf("polarRotation vs SVD: worst entry error %.3g (det F > 0), %.3g (det F < 0)\n", worst, worstInverted);
}
