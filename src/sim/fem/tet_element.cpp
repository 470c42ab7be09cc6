#include "sim/fem/tet_element.h"

#include <Eigen/Dense>
#include <Eigen/SVD>

#include <stdexcept>
#include <string>

namespace mfem::fem {

Lame lameFromYoung(double youngModulus, double poissonRatio) {
  if (!(youngModulus > 0.0) || !(poissonRatio > -1.0 && poissonRatio < 0.5)) {
    throw std::invalid_argument("material: need E > 0 and -1 < nu < 0.5, got E = " +
                                std::to_string(youngModulus) + ", nu = " + std::to_string(poissonRatio));
  }
  const double lambda = youngModulus * poissonRatio / ((1.0 + poissonRatio) * (1.0 - 2.0 * poissonRatio));
  const double mu = youngModulus / (2.0 * (1.0 + poissonRatio));
  return {lambda, mu};
}

TetElement initTetElement(const std::array<Vec3, 4>& rest, const Lame& lame) {
  Mat3 dm;
  dm << rest[1] - rest[0], rest[2] - rest[0], rest[3] - rest[0];
  const double det = dm.determinant();
  // Relative to the edge lengths cubed, so the check does not depend on the mesh's unit.
  const double scale = (rest[1] - rest[0]).norm() * (rest[2] - rest[0]).norm() * (rest[3] - rest[0]).norm();
  constexpr double kDegenerateRelativeVolume = 1e-12;  // far below any usable tet, above round-off
  if (!(det > kDegenerateRelativeVolume * scale)) {
    throw std::invalid_argument("tet is degenerate or negatively oriented (det Dm = " + std::to_string(det) + ")");
  }
  TetElement e;
  e.restInverse = dm.inverse();
  e.volume = det / 6.0;
  // Row k of Dm^-1 is the gradient of the shape function of vertex k+1.
  for (int k = 0; k < 3; ++k) e.gradient[k + 1] = e.restInverse.row(k).transpose();
  e.gradient[0] = -(e.gradient[1] + e.gradient[2] + e.gradient[3]);
  for (int a = 0; a < 4; ++a) {
    for (int b = 0; b < 4; ++b) {
      const Vec3& ga = e.gradient[a];
      const Vec3& gb = e.gradient[b];
      e.stiffness[4 * a + b] = e.volume * (lame.lambda * ga * gb.transpose() + lame.mu * gb * ga.transpose() +
                                           lame.mu * ga.dot(gb) * Mat3::Identity());
    }
  }
  return e;
}

Mat3 deformationGradient(const TetElement& element, const std::array<Vec3, 4>& x) {
  Mat3 ds;
  ds << x[1] - x[0], x[2] - x[0], x[3] - x[0];
  return ds * element.restInverse;
}

Mat3 polarRotation(const Mat3& deformationGradient) {
  const Eigen::JacobiSVD<Mat3> svd(deformationGradient, Eigen::ComputeFullU | Eigen::ComputeFullV);
  Mat3 u = svd.matrixU();
  const Mat3& v = svd.matrixV();
  // Singular values are sorted descending, so column 2 is the smallest.
  if ((u * v.transpose()).determinant() < 0.0) u.col(2) = -u.col(2);
  return u * v.transpose();
}

namespace {
// u_b = R^T x_b - X_b: the displacement in the element's unrotated frame. Its mean (a translation,
// which K maps to zero) is removed so that far-from-origin elements lose no digits in the energy.
std::array<Vec3, 4> localDisplacement(const Mat3& rotation, const std::array<Vec3, 4>& rest,
                                      const std::array<Vec3, 4>& x) {
  std::array<Vec3, 4> u;
  Vec3 mean = Vec3::Zero();
  for (int b = 0; b < 4; ++b) {
    u[b] = rotation.transpose() * x[b] - rest[b];
    mean += 0.25 * u[b];
  }
  for (Vec3& ub : u) ub -= mean;
  return u;
}
}  // namespace

std::array<Vec3, 4> corotatedForces(const TetElement& element, const Mat3& rotation,
                                    const std::array<Vec3, 4>& rest, const std::array<Vec3, 4>& x) {
  const std::array<Vec3, 4> u = localDisplacement(rotation, rest, x);
  std::array<Vec3, 4> f;
  for (int a = 0; a < 4; ++a) {
    Vec3 local = Vec3::Zero();
    for (int b = 0; b < 4; ++b) local += element.stiffness[4 * a + b] * u[b];
    f[a] = -(rotation * local);
  }
  return f;
}

double corotatedEnergy(const TetElement& element, const Mat3& rotation, const std::array<Vec3, 4>& rest,
                       const std::array<Vec3, 4>& x) {
  const std::array<Vec3, 4> u = localDisplacement(rotation, rest, x);
  double energy = 0.0;
  for (int a = 0; a < 4; ++a) {
    for (int b = 0; b < 4; ++b) energy += u[a].dot(element.stiffness[4 * a + b] * u[b]);
  }
  return 0.5 * energy;
}

}  // namespace mfem::fem
