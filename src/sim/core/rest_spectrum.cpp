#include "sim/core/rest_spectrum.h"

#include "sim/core/point_response.h"

#include <Eigen/Eigenvalues>

#include <algorithm>
#include <cmath>
#include <random>
#include <stdexcept>
#include <string>

namespace mfem::sim::core {
namespace {

using Field = std::vector<Vec3>;

double dot(const Field& a, const Field& b) {
  double s = 0.0;
  for (std::size_t i = 0; i < a.size(); ++i) s += glm::dot(a[i], b[i]);
  return s;
}

double maxLength(const Field& a) {
  double m = 0.0;
  for (const Vec3& v : a) m = std::max(m, glm::length(v));
  return m;
}

// w = M^-1/2 K M^-1/2 q, K v by central differences of the internal forces about the state `at`.
Field applyOperator(const PointData& d, const Material& material, const Field& at, const Field& q, ThreadPool* pool) {
  const std::size_t n = d.size();
  Field v(n);
  const auto invSqrtMass = [&](std::size_t i) { return d.mass[i] > 0.0 ? 1.0 / std::sqrt(d.mass[i]) : 0.0; };
  for (std::size_t i = 0; i < n; ++i) v[i] = q[i] * invSqrtMass(i);
  const double e = 1e-6 * d.meanEdge / std::max(maxLength(v), 1e-300);
  Field plus = at, minus = at;
  for (std::size_t i = 0; i < n; ++i) {
    plus[i] += e * v[i];
    minus[i] -= e * v[i];
  }
  const Field fp = internalForces(d, plus, material, pool), fm = internalForces(d, minus, material, pool);
  Field w(n);
  for (std::size_t i = 0; i < n; ++i) w[i] = (fm[i] - fp[i]) / (2.0 * e) * invSqrtMass(i);
  return w;
}

}  // namespace

SpectrumEstimate estimateRestSpectrum(const PointData& d, const Material& material, int steps, ThreadPool* pool) {
  return estimateSpectrum(d, material, d.restPosition, steps, pool);
}

SpectrumEstimate estimateSpectrum(const PointData& d, const Material& material, const std::vector<Vec3>& at, int steps,
                                  ThreadPool* pool) {
  const std::size_t n = d.size();
  if (at.size() != n)
    throw std::invalid_argument("estimateSpectrum: expected " + std::to_string(n) + " positions, got " +
                                std::to_string(at.size()));
  steps = int(std::min<std::size_t>(std::size_t(std::max(steps, 1)), 3 * n));
  std::mt19937 rng(20041);  // fixed: the same mesh and material always give the same estimate
  std::uniform_real_distribution<double> uniform(-1.0, 1.0);
  Field q(n), previous(n, Vec3(0.0));
  for (Vec3& v : q) v = Vec3(uniform(rng), uniform(rng), uniform(rng));
  double norm = std::sqrt(dot(q, q));
  for (Vec3& v : q) v /= norm;
  std::vector<double> alpha, beta;  // T's diagonal and off-diagonal
  double b = 0.0;
  for (int k = 0; k < steps; ++k) {
    Field w = applyOperator(d, material, at, q, pool);
    const double a = dot(q, w);
    for (std::size_t i = 0; i < n; ++i) w[i] -= a * q[i] + b * previous[i];
    alpha.push_back(a);
    b = std::sqrt(dot(w, w));
    if (!(b > 1e-14 * std::abs(a)) || k + 1 == steps) break;  // invariant subspace found, or done
    beta.push_back(b);
    previous = std::move(q);
    q = std::move(w);
    for (Vec3& v : q) v /= b;
  }
  const Eigen::Index m = Eigen::Index(alpha.size());
  Eigen::VectorXd diagonal = Eigen::Map<Eigen::VectorXd>(alpha.data(), m);
  Eigen::VectorXd offDiagonal = Eigen::Map<Eigen::VectorXd>(beta.data(), m - 1);
  Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> es;
  es.computeFromTridiagonal(diagonal, offDiagonal, Eigen::ComputeEigenvectors);
  SpectrumEstimate r;
  r.steps = int(m);
  r.ritz = es.eigenvalues()(m - 1);
  r.omegaSquared = r.ritz + b * std::abs(es.eigenvectors()(m - 1, m - 1));
  return r;
}

double RestSpectrum::omegaSquared(const PointData& data, const Material& m, ThreadPool* pool) {
  const auto sameShape = [&](const Material& c) {
    return c.nu == m.nu && c.kv * m.E == m.kv * c.E && c.stabilization == m.stabilization &&
           info(c.model).restTangent == info(m.model).restTangent;
  };
  if (!cached_ || !sameShape(cached_->material))
    cached_ = Cached{m, estimateRestSpectrum(data, m, kLanczosSteps, pool)};
  const Material& c = cached_->material;
  return cached_->estimate.omegaSquared * (m.E / c.E) * (c.density / m.density);
}

StabilityScale RestSpectrum::scale(const PointData& data, const Settings& settings, ThreadPool* pool) {
  StabilityScale s{data.minSpacing, 0.0};
  if (settings.substepRule == SubstepRule::Spectral) s.restOmegaSquared = omegaSquared(data, settings.material, pool);
  return s;
}

}  // namespace mfem::sim::core
