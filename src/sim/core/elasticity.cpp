#include "sim/core/elasticity.h"

#include <algorithm>
#include <cmath>

namespace mfem::sim::core {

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

Mat3 greenStrain(const Mat3& F) { return 0.5 * (glm::transpose(F) * F - Mat3(1.0)); }

Mat3 hookeStress(const Mat3& E, Real lambda, Real mu) {
  const Real trace = E[0][0] + E[1][1] + E[2][2];
  return lambda * trace * Mat3(1.0) + 2.0 * mu * E;
}

Mat3 cofactor(const Mat3& F) {
  return Mat3(glm::cross(F[1], F[2]), glm::cross(F[2], F[0]), glm::cross(F[0], F[1]));
}

Mat3 forceMatrix(const Mat3& F, const Mat3& P, Real volume, Real kv) {
  return -volume * P - kv * volume * (glm::determinant(F) - 1.0) * cofactor(F);
}

Real stvkEnergyDensity(const Mat3& E, Real lambda, Real mu) {
  Real ee = 0.0;
  for (int c = 0; c < 3; ++c)
    for (int r = 0; r < 3; ++r) ee += E[c][r] * E[c][r];
  const Real trace = E[0][0] + E[1][1] + E[2][2];
  return mu * ee + 0.5 * lambda * trace * trace;
}

Real volumeEnergyDensity(const Mat3& F, Real kv) {
  const Real dv = glm::determinant(F) - 1.0;
  return 0.5 * kv * dv * dv;
}

Mat3 neoHookeanStress(const Mat3& F, Real lambda, Real mu) {
  const Real lam = lambda + mu, alpha = 1.0 + mu / lam;
  return mu * F + lam * (glm::determinant(F) - alpha) * cofactor(F);
}

Real neoHookeanEnergyDensity(const Mat3& F, Real lambda, Real mu) {
  const Real lam = lambda + mu, dj = glm::determinant(F) - 1.0;
  const Real ic = glm::dot(F[0], F[0]) + glm::dot(F[1], F[1]) + glm::dot(F[2], F[2]);
  return 0.5 * mu * (ic - 3.0) - mu * dj + 0.5 * lam * dj * dj;
}

Mat3 polarRotation(const Mat3& F) {
  // N(F) with q = (v, w): tr(R^T F) = v^T (F + F^T - tr F I) v + 2 w v.z + w^2 tr F.
  const Real trace = F[0][0] + F[1][1] + F[2][2];
  const Vec3 z(F[1][2] - F[2][1], F[2][0] - F[0][2], F[0][1] - F[1][0]);
  const Real c = std::sqrt((glm::dot(F[0], F[0]) + glm::dot(F[1], F[1]) + glm::dot(F[2], F[2])) / 3.0);
  if (!(c > 0.0)) return Mat3(1.0);  // F = 0: every rotation is as far
  glm::dmat4 N(0.0);
  for (int col = 0; col < 3; ++col) {
    for (int row = 0; row < 3; ++row) N[col][row] = F[col][row] + F[row][col];
    N[col][col] += c - trace;
    N[col][3] = N[3][col] = z[col];
  }
  N[3][3] = trace + c;
  // After the first squaring M is positive semi-definite with trace 1, so its next trace, the sum
  // of its squared eigenvalues, is 1 exactly when M is rank one: stop there (near rest after 1-2).
  glm::dmat4 M = N;
  for (int k = 0; k < kRotationSquarings; ++k) {
    M = M * M;
    const Real t = M[0][0] + M[1][1] + M[2][2] + M[3][3];  // > 0: the sum of the squared eigenvalues
    M /= t;
    if (k > 0 && t > 1.0 - kRotationRankOne) break;
  }
  int best = 0;  // M ~ q q^T: its longest column is the most accurate multiple of q
  for (int col = 1; col < 4; ++col)
    if (glm::dot(M[col], M[col]) > glm::dot(M[best], M[best])) best = col;
  const glm::dvec4 q = glm::normalize(N * M[best]);
  const Vec3 v(q);
  const Real w = q.w;
  const Mat3 K(Vec3(0.0, v.z, -v.y), Vec3(-v.z, 0.0, v.x), Vec3(v.y, -v.x, 0.0));  // K x = v x x
  return (w * w - glm::dot(v, v)) * Mat3(1.0) + 2.0 * glm::outerProduct(v, v) + 2.0 * w * K;
}

Mat3 corotatedStress(const Mat3& F, const Mat3& R, Real lambda, Real mu) {
  return 2.0 * mu * (F - R) + lambda * (glm::determinant(F) - 1.0) * cofactor(F);
}

Real corotatedEnergyDensity(const Mat3& F, const Mat3& R, Real lambda, Real mu) {
  const Mat3 D = F - R;
  const Real dj = glm::determinant(F) - 1.0;
  return mu * (glm::dot(D[0], D[0]) + glm::dot(D[1], D[1]) + glm::dot(D[2], D[2])) + 0.5 * lambda * dj * dj;
}

Real vonMises(const Mat3& stress) {
  const Real mean = (stress[0][0] + stress[1][1] + stress[2][2]) / 3.0;
  const Mat3 dev = stress - mean * Mat3(1.0);
  Real ss = 0.0;
  for (int c = 0; c < 3; ++c)
    for (int r = 0; r < 3; ++r) ss += dev[c][r] * dev[c][r];
  return std::sqrt(1.5 * ss);
}

PointResponse pointResponse(const Mat3& F, Real volume, MaterialModel model, Real lambda, Real mu, Real kv) {
  PointResponse r;
  r.F = F;
  Mat3 P(0.0);
  switch (model) {
    case MaterialModel::StVK: {
      const Mat3 E = greenStrain(F);
      r.stress = hookeStress(E, lambda, mu);
      P = F * r.stress;
      r.energyDensity = stvkEnergyDensity(E, lambda, mu);
      break;
    }
    case MaterialModel::NeoHookean:
      P = neoHookeanStress(F, lambda, mu);
      r.stress = P * glm::transpose(F);
      r.energyDensity = neoHookeanEnergyDensity(F, lambda, mu);
      break;
    case MaterialModel::Corotated: {
      const Mat3 R = polarRotation(F);
      P = corotatedStress(F, R, lambda, mu);
      r.stress = P * glm::transpose(F);
      r.energyDensity = corotatedEnergyDensity(F, R, lambda, mu);
      break;
    }
  }
  r.forceMatrix = forceMatrix(F, P, volume, kv);
  r.energyDensity += volumeEnergyDensity(F, kv);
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

}  // namespace mfem::sim::core
