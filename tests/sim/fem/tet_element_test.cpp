// Tests src/sim/fem/tet_element.cpp: rest data, polar rotation, corotated forces and energy.
#include "sim/fem/tet_element.h"

#include <Eigen/Geometry>
#include <gtest/gtest.h>

#include <stdexcept>

namespace mfem::fem {
namespace {

const std::array<Vec3, 4> kRest{Vec3(0.1, 0.0, 0.0), Vec3(1.1, 0.1, 0.0), Vec3(0.2, 0.9, 0.1), Vec3(0.0, 0.2, 1.2)};
const Lame kLame = lameFromYoung(1e6, 0.3);

Mat3 arbitraryRotation90() { return Eigen::AngleAxisd(M_PI / 2, Vec3(1.0, 2.0, -0.5).normalized()).toRotationMatrix(); }

std::array<Vec3, 4> deformed() {
  Mat3 f;
  f << 1.1, 0.2, -0.05, 0.03, 0.9, 0.1, -0.1, 0.05, 1.05;
  std::array<Vec3, 4> x;
  for (int k = 0; k < 4; ++k) x[k] = arbitraryRotation90() * f * kRest[k] + Vec3(0.3, -0.2, 0.7);
  x[2] += Vec3(0.02, -0.01, 0.03);  // not affine-only: perturb one vertex
  return x;
}

TEST(TetElement, VolumeAndGradientsOfUnitCornerTet) {
  const TetElement e = initTetElement({Vec3(0, 0, 0), Vec3(1, 0, 0), Vec3(0, 1, 0), Vec3(0, 0, 1)}, kLame);
  constexpr double kTol = 1e-14;  // exact arithmetic on small integers, round-off only
  EXPECT_NEAR(e.volume, 1.0 / 6.0, kTol);
  EXPECT_NEAR((e.gradient[0] - Vec3(-1, -1, -1)).norm(), 0.0, kTol);
  EXPECT_NEAR((e.gradient[3] - Vec3(0, 0, 1)).norm(), 0.0, kTol);
}

TEST(TetElement, StiffnessIsSymmetricWithRigidNullSpace) {
  const TetElement e = initTetElement(kRest, kLame);
  constexpr double kRelTol = 1e-12;  // round-off relative to the largest block entry
  const double scale = e.stiffness[0].norm();
  for (int a = 0; a < 4; ++a) {
    Mat3 rowSum = Mat3::Zero();
    for (int b = 0; b < 4; ++b) {
      EXPECT_LT((e.stiffness[4 * a + b] - e.stiffness[4 * b + a].transpose()).norm(), kRelTol * scale);
      rowSum += e.stiffness[4 * a + b];
    }
    EXPECT_LT(rowSum.norm(), kRelTol * scale) << "translation must give no force";
  }
  // Infinitesimal rotation w x X is also in the null space of linear elasticity.
  const Vec3 w(0.3, -0.7, 0.2);
  for (int a = 0; a < 4; ++a) {
    Vec3 f = Vec3::Zero();
    for (int b = 0; b < 4; ++b) f += e.stiffness[4 * a + b] * w.cross(kRest[b]);
    EXPECT_LT(f.norm(), kRelTol * scale * 10.0);
  }
}

TEST(TetElement, DegenerateOrInvertedTetThrows) {
  EXPECT_THROW(initTetElement({Vec3(0, 0, 0), Vec3(1, 0, 0), Vec3(2, 0, 0), Vec3(0, 0, 1)}, kLame),
               std::invalid_argument);
  EXPECT_THROW(initTetElement({Vec3(0, 0, 0), Vec3(0, 1, 0), Vec3(1, 0, 0), Vec3(0, 0, 1)}, kLame),
               std::invalid_argument);
  EXPECT_THROW(lameFromYoung(1e6, 0.5), std::invalid_argument);
  EXPECT_THROW(lameFromYoung(-1.0, 0.3), std::invalid_argument);
}

TEST(TetElement, PolarRotationRecoversRotationOfStretch) {
  Mat3 s;
  s << 1.3, 0.1, 0.0, 0.1, 0.8, 0.05, 0.0, 0.05, 1.1;  // symmetric positive definite
  const Mat3 q = arbitraryRotation90();
  constexpr double kTol = 1e-12;  // SVD round-off
  EXPECT_LT((polarRotation(q * s) - q).norm(), kTol);
  // Inverted element: still a proper rotation.
  const Mat3 r = polarRotation(q * s * Eigen::Vector3d(1, 1, -1).asDiagonal());
  EXPECT_NEAR(r.determinant(), 1.0, kTol);
  EXPECT_LT((r * r.transpose() - Mat3::Identity()).norm(), kTol);
}

TEST(TetElement, RigidMotionGivesZeroForceAndEnergy) {
  const TetElement e = initTetElement(kRest, kLame);
  const Mat3 q = arbitraryRotation90();
  std::array<Vec3, 4> x;
  for (int k = 0; k < 4; ++k) x[k] = q * kRest[k] + Vec3(5.0, -3.0, 2.0);
  const Mat3 r = polarRotation(deformationGradient(e, x));
  const std::array<Vec3, 4> f = corotatedForces(e, r, kRest, x);
  // Forces of a 1e-1 strain are ~1e5 N here; rigid motion must leave round-off only.
  constexpr double kForceTol = 1e-7;
  for (const Vec3& fa : f) EXPECT_LT(fa.norm(), kForceTol);
  EXPECT_LT(corotatedEnergy(e, r, kRest, x), 1e-14);
}

TEST(TetElement, ForcesSumToZeroWithZeroTorque) {
  const TetElement e = initTetElement(kRest, kLame);
  const std::array<Vec3, 4> x = deformed();
  const std::array<Vec3, 4> f = corotatedForces(e, polarRotation(deformationGradient(e, x)), kRest, x);
  Vec3 sum = Vec3::Zero(), torque = Vec3::Zero();
  double scale = 0.0;
  for (int k = 0; k < 4; ++k) {
    sum += f[k];
    torque += x[k].cross(f[k]);
    scale = std::max(scale, f[k].norm());
  }
  constexpr double kRelTol = 1e-11;  // round-off relative to the largest vertex force (and lever ~1 m)
  EXPECT_LT(sum.norm(), kRelTol * scale);
  EXPECT_LT(torque.norm(), kRelTol * scale) << "polar R makes R^T F symmetric, so the net torque vanishes";
}

TEST(TetElement, ForceIsNegativeEnergyGradient) {
  const TetElement e = initTetElement(kRest, kLame);
  const std::array<Vec3, 4> x = deformed();
  const std::array<Vec3, 4> f = corotatedForces(e, polarRotation(deformationGradient(e, x)), kRest, x);
  auto energy = [&](const std::array<Vec3, 4>& y) {
    return corotatedEnergy(e, polarRotation(deformationGradient(e, y)), kRest, y);
  };
  constexpr double kStep = 1e-6;     // central difference step, m (positions ~1 m)
  constexpr double kRelTol = 1e-6;   // O(h^2) truncation + cancellation, relative to |f|
  for (int k = 0; k < 4; ++k) {
    for (int c = 0; c < 3; ++c) {
      std::array<Vec3, 4> xp = x, xm = x;
      xp[k][c] += kStep;
      xm[k][c] -= kStep;
      const double derivative = (energy(xp) - energy(xm)) / (2.0 * kStep);
      EXPECT_NEAR(-derivative, f[k][c], kRelTol * f[k].norm()) << "vertex " << k << " axis " << c;
    }
  }
}

}  // namespace
}  // namespace mfem::fem
