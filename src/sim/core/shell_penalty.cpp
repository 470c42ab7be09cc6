#include "sim/core/shell_penalty.h"

#include "sim/core/thread_pool.h"

#include <Eigen/Eigenvalues>

#include <algorithm>
#include <cmath>

namespace mfem::sim::core {
namespace {

using Matrix10 = Eigen::Matrix<double, kShellBasis, kShellBasis>;

constexpr int kFirstQuadratic = 4;  // basis functions 4 .. 9 are the quadratic ones (ridged)

// The pseudo-inverse of a symmetric positive semi-definite A: eigenvalues below a relative
// threshold are dropped (a stencil flat in its linear part), never a NaN.
Matrix10 pseudoInverse(const Matrix10& A) {
  const Eigen::SelfAdjointEigenSolver<Matrix10> eig(A);
  const auto& values = eig.eigenvalues();
  const double cutoff = 1e-12 * std::max(values.maxCoeff(), 0.0);
  Eigen::Matrix<double, kShellBasis, 1> inverse;
  for (int k = 0; k < kShellBasis; ++k) inverse(k) = values(k) > cutoff ? 1.0 / values(k) : 0.0;
  return eig.eigenvectors() * inverse.asDiagonal() * eig.eigenvectors().transpose();
}

}  // namespace

std::array<Real, kShellBasis> shellBasis(const Vec3& y) {
  return {1.0, y.x, y.y, y.z, y.x * y.x, y.y * y.y, y.z * y.z, y.x * y.y, y.y * y.z, y.z * y.x};
}

void buildShellPenalty(PointData& d, const std::vector<std::uint8_t>& boundary) {
  const std::size_t n = d.size();
  std::vector<std::uint8_t> kept(n, 0), shell(n, 0);
  d.shellTets = 0;
  // shell: the point has a shell tet; kept: it has a tet that is not one. Shell points: shell && !kept.
  // Every shell tet leaves the tet term (tetVolume 0), also one with a corner that is no shell point:
  // that corner keeps the term on its other tets. (From 331f1e1 to 2ae1954 such a tet kept its term,
  // after a dragged liver whose E jumped 2.6e5-fold ran away without it; with the held step and the
  // substep clock since, that replay stays below the runaway limit on both backends either way, and
  // the term on those tets locked the thin limbs. The price: spx-drop keeps 2 of 12,936 render tets
  // folded after its impact, where the kept term came back to 0: docs/DESIGN.md section 2, Mixed
  // shell tets.)
  for (std::size_t t = 0; t < d.tets.size(); ++t) {
    if (!(d.tetVolume[t] > 0.0)) continue;
    const glm::uvec4 c = d.tets[t];
    const bool across = boundary[c[0]] && boundary[c[1]] && boundary[c[2]] && boundary[c[3]];
    for (int a = 0; a < 4; ++a) (across ? shell : kept)[c[a]] = 1;
    if (across) {
      d.tetVolume[t] = 0.0;
      ++d.shellTets;
    }
  }
  const auto penalised = [&](std::uint32_t i) { return shell[i] && !kept[i]; };
  d.shellPoints.clear();
  d.shellOffset.assign(1, 0);
  d.shellStencil.clear();
  d.shellBasis.clear();
  d.shellInverse.clear();
  d.shellForceMatrix.clear();
  for (std::uint32_t i = 0; i < n; ++i) {
    if (!penalised(i)) continue;
    const Real h = d.support[i];
    const std::uint32_t first = std::uint32_t(d.shellStencil.size());
    Real weights = 0.0;
    const auto add = [&](std::uint32_t q) {
      const Vec3 y = (d.restPosition[q] - d.restPosition[i]) / h;
      if (q != i && !(glm::dot(y, y) < kShellStencilRadius * kShellStencilRadius)) return;
      const Real w = std::pow(std::max(0.0, 1.0 - glm::dot(y, y)), 3);
      d.shellStencil.push_back(q);
      d.shellBasis.emplace_back(y, w);
      weights += w;
    };
    add(i);  // the point itself first
    for (std::uint32_t e = d.neighbourOffset[i]; e < d.neighbourOffset[i + 1]; ++e) add(d.neighbours[e]);
    const Real s = d.volume[i] / (h * h * weights);
    Matrix10 A = Matrix10::Zero();
    for (std::uint32_t e = first; e < d.shellStencil.size(); ++e) {
      d.shellBasis[e].w *= s;
      const auto b = shellBasis(Vec3(d.shellBasis[e]));
      const Eigen::Map<const Eigen::Matrix<double, kShellBasis, 1>> B(b.data());
      A += d.shellBasis[e].w * B * B.transpose();
    }
    const Real rho = kShellRidge * A.diagonal().mean();
    Matrix10 ridge = Matrix10::Zero();
    for (int m = kFirstQuadratic; m < kShellBasis; ++m) ridge(m, m) = rho;
    const Matrix10 inverse = pseudoInverse(A + ridge);
    const Matrix10 force = inverse + inverse * ridge * inverse;
    std::array<Real, 100> rows, forceRows;
    for (int a = 0; a < kShellBasis; ++a)
      for (int b = 0; b < kShellBasis; ++b) {
        rows[std::size_t(kShellBasis * a + b)] = inverse(a, b);
        forceRows[std::size_t(kShellBasis * a + b)] = force(a, b);
      }
    d.shellPoints.push_back(i);
    d.shellInverse.push_back(rows);
    d.shellForceMatrix.push_back(forceRows);
    d.shellOffset.push_back(std::uint32_t(d.shellStencil.size()));
  }
  // The gather lists, by counting.
  d.shellGatherOffset.assign(n + 1, 0);
  for (std::uint32_t q : d.shellStencil) ++d.shellGatherOffset[q + 1];
  for (std::size_t p = 0; p < n; ++p) d.shellGatherOffset[p + 1] += d.shellGatherOffset[p];
  d.shellGather.assign(d.shellStencil.size(), glm::uvec2(0));
  std::vector<std::uint32_t> next(d.shellGatherOffset.begin(), d.shellGatherOffset.end() - 1);
  for (std::uint32_t r = 0; r < d.shellPoints.size(); ++r)
    for (std::uint32_t e = d.shellOffset[r]; e < d.shellOffset[r + 1]; ++e)
      d.shellGather[next[d.shellStencil[e]]++] = glm::uvec2(e, r);
}

namespace {

// b_r = sum_e W_e B_e (u_q - u_i)^T, the fit's right-hand side; u(q) is point q's displacement.
template <class Displacement>
ShellCoefficients shellMoments(const PointData& d, const Displacement& u, std::uint32_t r) {
  const Vec3 ui = u(d.shellPoints[r]);
  ShellCoefficients b{};
  for (std::uint32_t e = d.shellOffset[r]; e < d.shellOffset[r + 1]; ++e) {
    const auto B = shellBasis(Vec3(d.shellBasis[e]));
    const Vec3 wu = d.shellBasis[e].w * (u(d.shellStencil[e]) - ui);
    for (int m = 0; m < kShellBasis; ++m) b[m] += B[m] * wu;
  }
  return b;
}

// The displacement accessor of a stored u (#N).
auto indexed(const std::vector<Vec3>& u) {
  return [&u](std::uint32_t q) { return u[q]; };
}

ShellCoefficients shellMoments(const PointData& d, const std::vector<Vec3>& u, std::uint32_t r) {
  return shellMoments(d, indexed(u), r);
}

ShellCoefficients times(const std::array<Real, 100>& rows, const ShellCoefficients& b) {
  ShellCoefficients c{};
  for (int a = 0; a < kShellBasis; ++a)
    for (int m = 0; m < kShellBasis; ++m) c[a] += rows[std::size_t(kShellBasis * a + m)] * b[m];
  return c;
}

// P_r = M_r b_r + u_i e_0.
template <class Displacement>
ShellCoefficients forceCoefficients(const PointData& d, const Displacement& u, std::uint32_t r) {
  ShellCoefficients P = times(d.shellForceMatrix[r], shellMoments(d, u, r));
  P[0] += u(d.shellPoints[r]);
  return P;
}

}  // namespace

ShellCoefficients shellFit(const PointData& d, const std::vector<Vec3>& u, std::uint32_t r) {
  return times(d.shellInverse[r], shellMoments(d, u, r));
}

ShellCoefficients shellForceCoefficients(const PointData& d, const std::vector<Vec3>& u, std::uint32_t r) {
  return forceCoefficients(d, indexed(u), r);
}

Real shellEnergy(const PointData& d, const std::vector<Vec3>& u, std::uint32_t r, Real k) {
  const ShellCoefficients c = shellFit(d, u, r);
  const Vec3 ui = u[d.shellPoints[r]];
  Real sum = 0.0;
  for (std::uint32_t e = d.shellOffset[r]; e < d.shellOffset[r + 1]; ++e) {
    const auto B = shellBasis(Vec3(d.shellBasis[e]));
    Vec3 residual = u[d.shellStencil[e]] - ui;
    for (int m = 0; m < kShellBasis; ++m) residual -= B[m] * c[m];
    sum += d.shellBasis[e].w * glm::dot(residual, residual);
  }
  return 0.5 * k * sum;
}

namespace {

// z_e = B_e^T P_r for the entries of shell point r.
template <class Displacement>
void predictEntries(const PointData& d, const Displacement& u, std::uint32_t r, std::vector<Vec3>& z) {
  const ShellCoefficients P = forceCoefficients(d, u, r);
  for (std::uint32_t e = d.shellOffset[r]; e < d.shellOffset[r + 1]; ++e) {
    const auto B = shellBasis(Vec3(d.shellBasis[e]));
    Vec3 prediction(0.0);
    for (int m = 0; m < kShellBasis; ++m) prediction += B[m] * P[m];
    z[e] = prediction;
  }
}

}  // namespace

void shellPredictions(const PointData& d, const std::vector<Vec3>& u, std::vector<Vec3>& z, ThreadPool* pool) {
  z.resize(d.shellStencil.size());
  forEach(pool, d.shellPoints.size(), [&](std::size_t begin, std::size_t end) {
    for (auto r = std::uint32_t(begin); r < end; ++r) predictEntries(d, indexed(u), r, z);
  });
}

void shellPredictionsAt(const PointData& d, const std::vector<Vec3>& x, std::size_t begin, std::size_t end,
                        std::vector<Vec3>& z) {
  const auto displacement = [&](std::uint32_t q) { return x[q] - d.restPosition[q]; };
  for (auto r = std::uint32_t(begin); r < end; ++r) predictEntries(d, displacement, r, z);
}

Vec3 shellForce(const PointData& d, const std::vector<Vec3>& u, const std::vector<Vec3>& z, std::uint32_t q, Real k) {
  Vec3 f(0.0);
  for (std::uint32_t g = d.shellGatherOffset[q]; g < d.shellGatherOffset[q + 1]; ++g) {
    const std::uint32_t e = d.shellGather[g].x;
    f += d.shellBasis[e].w * (u[q] - z[e]);
  }
  return -k * f;
}

}  // namespace mfem::sim::core
