#include "sim/core/integration_correction.h"

#include "mesh/boundary.h"
#include "sim/core/elasticity.h"

#include <Eigen/Dense>

#include <algorithm>
#include <cmath>

namespace mfem::sim::core {
namespace {

constexpr double kTolerance = 1e-12;  // CG: relative residual of the constraint system
constexpr int kMaxIterations = 20000;

// (1, x): the linear fields' basis at x (the fits and the null space below).
Eigen::Vector4d linearBasis(const Vec3& x) { return {1.0, x.x, x.y, x.z}; }
Eigen::RowVector3d row(const Vec3& v) { return {v.x, v.y, v.z}; }

// One point's stencil {i} U N(i): the members, their weights omega and the inverse of the
// weighted linear-fit moments sum omega phi phi^T, phi = (1, X_p - X_i).
struct Stencils {
  std::vector<std::uint32_t> offset, member;
  std::vector<double> omega;
  std::vector<Eigen::Matrix4d> fitInverse;
};

Stencils stencils(const PointData& d, Kernel kernel) {
  Stencils s;
  const std::size_t n = d.size();
  s.offset.assign(1, 0);
  s.fitInverse.resize(n);
  for (std::uint32_t i = 0; i < n; ++i) {
    const double w0 = kernelWeight(kernel, 0.0, d.support[i]);
    Eigen::Matrix4d moments = Eigen::Matrix4d::Zero();
    const auto add = [&](std::uint32_t p) {
      const Vec3 dx = d.restPosition[p] - d.restPosition[i];
      const double omega = kernelWeight(kernel, glm::length(dx), d.support[i]) / w0;
      const Eigen::Vector4d phi = linearBasis(dx);
      moments += omega * phi * phi.transpose();
      s.member.push_back(p);
      s.omega.push_back(omega);
    };
    add(i);
    for (std::uint32_t e = d.neighbourOffset[i]; e < d.neighbourOffset[i + 1]; ++e) add(d.neighbours[e]);
    s.offset.push_back(std::uint32_t(s.member.size()));
    s.fitInverse[i] = moments.completeOrthogonalDecomposition().pseudoInverse();
  }
  return s;
}

// mu_p - fit_i(mu)(X_p) for each member p of i's stencil, in stencil order (i first).
void fitResidual(const PointData& d, const Stencils& s, std::uint32_t i, const std::vector<Vec3>& mu,
                 std::vector<Vec3>& residual) {
  Eigen::Matrix<double, 4, 3> rhs = Eigen::Matrix<double, 4, 3>::Zero();
  const Vec3 Xi = d.restPosition[i];
  for (std::uint32_t e = s.offset[i]; e < s.offset[i + 1]; ++e) {
    const std::uint32_t p = s.member[e];
    rhs += s.omega[e] * linearBasis(d.restPosition[p] - Xi) * row(mu[p]);
  }
  const Eigen::Matrix<double, 4, 3> c = s.fitInverse[i] * rhs;
  residual.resize(s.offset[i + 1] - s.offset[i]);
  for (std::uint32_t e = s.offset[i]; e < s.offset[i + 1]; ++e) {
    const std::uint32_t p = s.member[e];
    const Eigen::RowVector3d fit = linearBasis(d.restPosition[p] - Xi).transpose() * c;
    residual[e - s.offset[i]] = mu[p] - Vec3(fit(0), fit(1), fit(2));
  }
}

// L(mu)_p = sum_{i: p in stencil i} V_i^2 omega_ip (mu_p - fit_i(mu)(X_p)).
void apply(const PointData& d, const Stencils& s, const std::vector<Vec3>& mu, std::vector<Vec3>& out) {
  std::fill(out.begin(), out.end(), Vec3(0.0));
  std::vector<Vec3> residual;
  for (std::uint32_t i = 0; i < d.size(); ++i) {
    fitResidual(d, s, i, mu, residual);
    const double v2 = d.volume[i] * d.volume[i];
    for (std::uint32_t e = s.offset[i]; e < s.offset[i + 1]; ++e)
      out[s.member[e]] += v2 * s.omega[e] * residual[e - s.offset[i]];
  }
}

double maxLength(const std::vector<Vec3>& v) {
  double m = 0.0;
  for (const Vec3& x : v) m = std::max(m, glm::length(x));
  return m;
}

// Removes from r its least-squares part along the linear fields (1, X), per component: the
// system's null space, which the exact constraint is orthogonal to up to rounding.
void removeLinearPart(const std::vector<Vec3>& X, std::vector<Vec3>& r) {
  Eigen::Matrix4d G = Eigen::Matrix4d::Zero();
  Eigen::Matrix<double, 4, 3> b = Eigen::Matrix<double, 4, 3>::Zero();
  for (std::size_t p = 0; p < X.size(); ++p) {
    const Eigen::Vector4d phi = linearBasis(X[p]);
    G += phi * phi.transpose();
    b += phi * row(r[p]);
  }
  const Eigen::Matrix<double, 4, 3> c = G.completeOrthogonalDecomposition().solve(b);
  for (std::size_t p = 0; p < X.size(); ++p) {
    const Eigen::RowVector3d lin = linearBasis(X[p]).transpose() * c;
    r[p] -= Vec3(lin(0), lin(1), lin(2));
  }
}

}  // namespace

std::vector<Vec3> boundaryAreaVectors(const mesh::TetMesh& mesh) {
  std::vector<Vec3> b(mesh.position.size(), Vec3(0.0));
  for (const glm::uvec3& f : mesh::boundaryFaces(mesh)) {
    const Vec3 a = mesh.position[f[0]];
    const Vec3 area = glm::cross(Vec3(mesh.position[f[1]]) - a, Vec3(mesh.position[f[2]]) - a) / 6.0;  // A n / 3
    for (int c = 0; c < 3; ++c) b[f[c]] += area;
  }
  return b;
}

std::vector<Vec3> integratedGradients(const PointData& d) {
  std::vector<Vec3> g(d.size(), Vec3(0.0));
  for (std::uint32_t i = 0; i < d.size(); ++i) {
    g[i] += d.volume[i] * d.di[i];
    for (std::uint32_t e = d.neighbourOffset[i]; e < d.neighbourOffset[i + 1]; ++e)
      g[d.neighbours[e]] += d.volume[i] * d.dij[e];
  }
  return g;
}

IntegrationCorrection correctIntegration(PointData& d, const mesh::TetMesh& mesh, Kernel kernel) {
  IntegrationCorrection result;
  const std::size_t n = d.size();
  const std::vector<Vec3> b = boundaryAreaVectors(mesh);
  const double scale = std::max(maxLength(b), 1e-300);
  std::vector<Vec3> r = integratedGradients(d);
  for (std::size_t p = 0; p < n; ++p) r[p] = b[p] - r[p];
  result.residualBefore = maxLength(r) / scale;
  removeLinearPart(d.restPosition, r);

  // Conjugate gradients on L mu = r, the three components in lockstep.
  const Stencils s = stencils(d, kernel);
  std::vector<Vec3> mu(n, Vec3(0.0)), res = r, dir = r, Ld(n);
  const auto dot = [&](const std::vector<Vec3>& a, const std::vector<Vec3>& c) {
    Vec3 sum(0.0);
    for (std::size_t p = 0; p < n; ++p) sum += a[p] * c[p];
    return sum;
  };
  const Vec3 start = dot(res, res);
  Vec3 rr = start;
  for (; result.iterations < kMaxIterations; ++result.iterations) {
    bool done = true;
    for (int c = 0; c < 3; ++c) done = done && !(rr[c] > kTolerance * kTolerance * start[c]);
    if (done) break;
    apply(d, s, dir, Ld);
    const Vec3 dLd = dot(dir, Ld);
    Vec3 alpha(0.0);
    for (int c = 0; c < 3; ++c) alpha[c] = dLd[c] > 0.0 ? rr[c] / dLd[c] : 0.0;
    for (std::size_t p = 0; p < n; ++p) {
      mu[p] += alpha * dir[p];
      res[p] -= alpha * Ld[p];
    }
    const Vec3 next = dot(res, res);
    Vec3 beta(0.0);
    for (int c = 0; c < 3; ++c) beta[c] = rr[c] > 0.0 ? next[c] / rr[c] : 0.0;
    for (std::size_t p = 0; p < n; ++p) dir[p] = res[p] + beta * dir[p];
    rr = next;
  }

  // delta_ip = omega_ip V_i (mu_p - fit_i(mu)(X_p)).
  double largestD = 0.0, largestDelta = 0.0;
  std::vector<Vec3> residual;
  for (std::uint32_t i = 0; i < n; ++i) {
    fitResidual(d, s, i, mu, residual);
    const std::uint32_t first = s.offset[i];
    const auto delta = [&](std::uint32_t e) { return s.omega[e] * d.volume[i] * residual[e - first]; };
    largestD = std::max(largestD, glm::length(d.di[i]));
    largestDelta = std::max(largestDelta, glm::length(delta(first)));
    d.di[i] += delta(first);  // the stencil's first member is i itself
    for (std::uint32_t e = d.neighbourOffset[i], m = first + 1; e < d.neighbourOffset[i + 1]; ++e, ++m) {
      largestD = std::max(largestD, glm::length(d.dij[e]));
      largestDelta = std::max(largestDelta, glm::length(delta(m)));
      d.dij[e] += delta(m);
    }
  }
  result.largestChange = largestD > 0.0 ? largestDelta / largestD : 0.0;
  std::vector<Vec3> after = integratedGradients(d);
  for (std::size_t p = 0; p < n; ++p) after[p] = b[p] - after[p];
  result.residualAfter = maxLength(after) / scale;
  return result;
}

}  // namespace mfem::sim::core
