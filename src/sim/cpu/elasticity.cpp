#include "sim/cpu/elasticity.h"

#include <algorithm>
#include <cmath>

namespace mfem::sim::cpu {

Real kernelPoly6(Real s) {
  if (s < 0.0 || s >= 1.0) return 0.0;
  const Real t = 1.0 - s * s;
  return t * t * t;
}

Real kernelSpiky(Real s) {
  if (s < 0.0 || s >= 1.0) return 0.0;
  const Real t = 1.0 - s;
  return t * t * t;
}

Real kernelBlobby(Real s) {
  if (s < 0.0 || s >= 1.0) return 0.0;
  return std::exp(-4.0 * s * s) - std::exp(-4.0);
}

Real kernelWeight(Kernel kernel, Real r, Real h) {
  const Real s = r / h;
  switch (kernel) {
    case Kernel::Normal: return kernelPoly6(s);
    case Kernel::Spiky: return kernelSpiky(s);
    case Kernel::Blobby: return kernelBlobby(s);
  }
  return 0.0;
}

Real dragWeight(Kernel kernel, Real r, Real h) { return kernelWeight(kernel, r, h) / kernelWeight(kernel, 0.0, h); }

Real kernelNormalisation(Kernel kernel, Real h) {
  // A 2000-interval Simpson rule of the smooth integrand is exact to ~1e-12 and works for every
  // kernel alike (the blobby integral has no tidy closed form).
  constexpr int kIntervals = 2000;
  Real sum = 0.0;
  for (int k = 0; k <= kIntervals; ++k) {
    const Real s = static_cast<Real>(k) / kIntervals;
    const Real weight = (k == 0 || k == kIntervals) ? 1.0 : (k % 2 ? 4.0 : 2.0);
    sum += weight * kernelWeight(kernel, s, 1.0) * s * s;
  }
  const Real integral = sum / (3.0 * kIntervals) * 4.0 * 3.14159265358979323846;
  return 1.0 / (integral * h * h * h);
}

Mat3 mlsGradientTerm(const Vec3& xi, const Vec3& xj, const Vec3& dij) {
  return glm::outerProduct(xj - xi, dij);
}

Mat3 greenStrain(const Mat3& F) { return 0.5 * (glm::transpose(F) * F - Mat3(1.0)); }

Mat3 hookeStress(const Mat3& E, Real lambda, Real mu) {
  const Real trace = E[0][0] + E[1][1] + E[2][2];
  return lambda * trace * Mat3(1.0) + 2.0 * mu * E;
}

Mat3 cofactor(const Mat3& F) {
  return Mat3(glm::cross(F[1], F[2]), glm::cross(F[2], F[0]), glm::cross(F[0], F[1]));
}

Mat3 forceMatrix(const Mat3& F, const Mat3& S, Real volume, Real kv) {
  return -volume * (F * S) - kv * volume * (glm::determinant(F) - 1.0) * cofactor(F);
}

Real strainEnergyDensity(const Mat3& F, const Mat3& E, Real lambda, Real mu, Real kv) {
  Real ee = 0.0;
  for (int c = 0; c < 3; ++c)
    for (int r = 0; r < 3; ++r) ee += E[c][r] * E[c][r];
  const Real trace = E[0][0] + E[1][1] + E[2][2];
  const Real dv = glm::determinant(F) - 1.0;
  return mu * ee + 0.5 * lambda * trace * trace + 0.5 * kv * dv * dv;
}

Real vonMises(const Mat3& stress) {
  const Real mean = (stress[0][0] + stress[1][1] + stress[2][2]) / 3.0;
  const Mat3 dev = stress - mean * Mat3(1.0);
  Real ss = 0.0;
  for (int c = 0; c < 3; ++c)
    for (int r = 0; r < 3; ++r) ss += dev[c][r] * dev[c][r];
  return std::sqrt(1.5 * ss);
}

PointResponse pointResponse(const Mat3& F, Real volume, Real lambda, Real mu, Real kv) {
  PointResponse r;
  r.F = F;
  const Mat3 E = greenStrain(F);
  r.stress = hookeStress(E, lambda, mu);
  r.forceMatrix = forceMatrix(F, r.stress, volume, kv);
  r.energyDensity = strainEnergyDensity(F, E, lambda, mu, kv);
  r.vonMises = vonMises(r.stress);
  r.detF = glm::determinant(F);
  r.stretch = equivalentStretch(F);
  return r;
}

Real equivalentStretch(const Mat3& F) {
  const Mat3 C = glm::transpose(F) * F;  // symmetric, eigenvalues sigma_i^2 >= 0
  const Real q = (C[0][0] + C[1][1] + C[2][2]) / 3.0;
  const Real offDiagonal = C[1][0] * C[1][0] + C[2][0] * C[2][0] + C[2][1] * C[2][1];
  const Real p2 = (C[0][0] - q) * (C[0][0] - q) + (C[1][1] - q) * (C[1][1] - q) + (C[2][2] - q) * (C[2][2] - q) +
                  2.0 * offDiagonal;
  Real largest = q, smallest = q;
  if (p2 > 0.0) {
    const Real p = std::sqrt(p2 / 6.0);
    const Real r = std::clamp(glm::determinant((C - q * Mat3(1.0)) / p) / 2.0, -1.0, 1.0);
    const Real phi = std::acos(r) / 3.0;
    largest = q + 2.0 * p * std::cos(phi);
    smallest = q + 2.0 * p * std::cos(phi + 2.0943951023931957);  // + 2 pi / 3
  }
  return std::sqrt(1.0 + std::max(std::abs(largest - 1.0), std::abs(smallest - 1.0)));
}

}  // namespace mfem::sim::cpu
