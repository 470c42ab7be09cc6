#include "sim/core/precompute.h"

#include "mesh/boundary.h"
#include "mesh/mesh_stats.h"
#include "sim/core/elasticity.h"
#include "sim/core/integration_correction.h"
#include "sim/core/neighbour_grid.h"
#include "sim/core/shell_penalty.h"

#include <Eigen/Eigenvalues>

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>

namespace mfem::sim::core {
namespace {

constexpr int kTetEdges[6][2] = {{0, 1}, {0, 2}, {0, 3}, {1, 2}, {1, 3}, {2, 3}};

void validate(const mesh::TetMesh& mesh, double supportFactor, double density, VolumeSource vs) {
  if (mesh.position.empty()) throw std::invalid_argument("initPointData: mesh has no points");
  if (vs == VolumeSource::LumpedTets && mesh.tets.empty())
    throw std::invalid_argument("initPointData: lumped volumes need tets (use KernelDensity)");
  if (!(supportFactor > 0.0) || !std::isfinite(supportFactor))
    throw std::invalid_argument("initPointData: support factor must be > 0, got " +
                                std::to_string(supportFactor));
  if (!(density > 0.0) || !std::isfinite(density))
    throw std::invalid_argument("initPointData: density must be > 0");
  for (std::size_t i = 0; i < mesh.position.size(); ++i)
    if (!std::isfinite(mesh.position[i].x + mesh.position[i].y + mesh.position[i].z))
      throw std::invalid_argument("initPointData: point " + std::to_string(i) + " is not finite");
  for (std::size_t t = 0; t < mesh.tets.size(); ++t)
    for (int c = 0; c < 4; ++c)
      if (mesh.tets[t][c] >= mesh.position.size())
        throw std::invalid_argument("initPointData: tet " + std::to_string(t) +
                                    " has an index out of range");
}

// Spacing for a bare point set: edge of the cube each point would own in the bounding box.
double pointSetSpacing(const std::vector<Vec3>& x) {
  Vec3 lo = x[0], hi = x[0];
  for (const Vec3& p : x) lo = glm::min(lo, p), hi = glm::max(hi, p);
  const Vec3 extent = glm::max(hi - lo, Vec3(1e-12));
  return std::cbrt(extent.x * extent.y * extent.z / double(x.size()));
}

struct Moment {
  Mat3 inverse{0.0};
  bool good = false;
};

// A_i^-1 through the eigen decomposition: conditioning is the eigenvalue ratio (not det); when
// it is too small the tiny eigen-directions are dropped (pseudo-inverse) rather than blown up.
Moment invertMoment(const Mat3& A, std::size_t count) {
  Eigen::Matrix3d m;
  for (int c = 0; c < 3; ++c)
    for (int r = 0; r < 3; ++r) m(r, c) = A[c][r];
  Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> es;
  es.compute(m);  // the iterative solver: computeDirect loses ~1e-7 relative on skewed spectra
  const Eigen::Vector3d ev = es.eigenvalues();  // ascending
  Moment out;
  out.good = count >= 4 && ev(2) > 0.0 && ev(0) >= kMinMomentConditioning * ev(2);
  if (out.good) {
    out.inverse = glm::inverse(A);
    return out;
  }
  Eigen::Matrix3d inv = Eigen::Matrix3d::Zero();
  for (int k = 0; k < 3; ++k)
    if (ev(2) > 0.0 && ev(k) >= kMinMomentConditioning * ev(2))
      inv += es.eigenvectors().col(k) * es.eigenvectors().col(k).transpose() / ev(k);
  for (int c = 0; c < 3; ++c)
    for (int r = 0; r < 3; ++r) out.inverse[c][r] = inv(r, c);
  return out;
}

Mat3 momentMatrix(const std::vector<Vec3>& X, std::uint32_t i,
                  const std::vector<std::uint32_t>& nb, Kernel kernel, Real h) {
  Mat3 A(0.0);
  for (std::uint32_t j : nb) {
    const Vec3 xij = X[j] - X[i];
    A += glm::outerProduct(xij, xij) * kernelWeight(kernel, glm::length(xij), h);
  }
  return A;
}

// Neighbours, h_i and A_i^-1 of one point, growing h_i until A_i is well conditioned.
void findNeighbours(PointData& d, const NeighbourGrid& grid, Kernel kernel, std::uint32_t i,
                    std::vector<std::uint32_t>& nb) {
  Real h = d.baseSupport;
  Moment moment;
  for (;;) {
    grid.query(d.restPosition[i], h, i, nb);
    moment = invertMoment(momentMatrix(d.restPosition, i, nb, kernel, h), nb.size());
    if (moment.good || h * kSupportGrowth > kMaxSupportGrowth * d.baseSupport * (1 + 1e-12)) break;
    h *= kSupportGrowth;
  }
  if (h > d.baseSupport) ++d.grownSupport;
  if (!moment.good) ++d.isolated;
  d.support[i] = h;
  d.momentInverse[i] = moment.inverse;
}

void buildForward(PointData& d, Kernel kernel) {
  const std::size_t n = d.size();
  NeighbourGrid grid(d.restPosition, d.baseSupport);
  d.support.assign(n, d.baseSupport);
  d.momentInverse.assign(n, Mat3(0.0));
  d.di.assign(n, Vec3(0.0));
  d.neighbourOffset.assign(1, 0);
  d.minSpacing = std::numeric_limits<Real>::infinity();
  std::vector<std::uint32_t> nb;
  for (std::uint32_t i = 0; i < n; ++i) {
    findNeighbours(d, grid, kernel, i, nb);
    for (std::uint32_t j : nb) {
      const Vec3 xij = d.restPosition[j] - d.restPosition[i];
      const Vec3 dij = d.momentInverse[i] * xij * kernelWeight(kernel, glm::length(xij), d.support[i]);
      d.neighbours.push_back(j);
      d.dij.push_back(dij);
      d.di[i] -= dij;
      d.minSpacing = std::min(d.minSpacing, glm::length(xij));
    }
    d.neighbourOffset.push_back(std::uint32_t(d.neighbours.size()));
  }
  if (!std::isfinite(d.minSpacing)) d.minSpacing = d.baseSupport;
}

void buildReverse(PointData& d) {
  const std::size_t n = d.size();
  d.reverseOffset.assign(n + 1, 0);
  for (std::uint32_t j : d.neighbours) ++d.reverseOffset[j + 1];
  for (std::size_t p = 0; p < n; ++p) d.reverseOffset[p + 1] += d.reverseOffset[p];
  d.reverseNeighbours.resize(d.neighbours.size());
  d.dkp.resize(d.neighbours.size());
  std::vector<std::uint32_t> fill(d.reverseOffset.begin(), d.reverseOffset.end() - 1);
  for (std::uint32_t k = 0; k < n; ++k)
    for (std::uint32_t e = d.neighbourOffset[k]; e < d.neighbourOffset[k + 1]; ++e) {
      const std::uint32_t slot = fill[d.neighbours[e]]++;
      d.reverseNeighbours[slot] = k;
      d.dkp[slot] = d.dij[e];
    }
}

void lumpedVolumes(PointData& d, const mesh::TetMesh& mesh) {
  d.volume.assign(d.size(), 0.0);
  for (const glm::uvec4& t : mesh.tets) {
    const Vec3 a = mesh.position[t[0]];
    const double vol =
        std::abs(glm::determinant(Mat3(mesh.position[t[1]] - a, mesh.position[t[2]] - a,
                                       mesh.position[t[3]] - a))) / 6.0;
    for (int c = 0; c < 4; ++c) d.volume[t[c]] += vol / 4.0;
  }
  for (std::size_t i = 0; i < d.size(); ++i)
    if (!(d.volume[i] > 0.0))
      throw std::invalid_argument("initPointData: point " + std::to_string(i) +
                                  " belongs to no tet of non-zero volume (zero mass)");
}

// Müller et al. 2004 section 4.1: m_i = s r^3 rho, rho_i = sum_j m_j W_ij, V_i = m_i / rho_i, with
// the scale s chosen so that the mean estimated density equals rho.
void kernelDensityVolumes(PointData& d, Kernel kernel, double spacing, double density) {
  const std::size_t n = d.size();
  std::vector<Real> rhoRaw(n, 0.0);
  const Real m0 = density * spacing * spacing * spacing;
  Real mean = 0.0;
  for (std::uint32_t i = 0; i < n; ++i) {
    const Real h = d.support[i], c = kernelNormalisation(kernel, h);
    Real rho = m0 * c * kernelWeight(kernel, 0.0, h);
    for (std::uint32_t e = d.neighbourOffset[i]; e < d.neighbourOffset[i + 1]; ++e)
      rho += m0 * c * kernelWeight(kernel, glm::length(d.restPosition[d.neighbours[e]] - d.restPosition[i]), h);
    rhoRaw[i] = rho;
    mean += rho / double(n);
  }
  const Real scale = density / mean;
  d.volume.resize(n);
  for (std::size_t i = 0; i < n; ++i) d.volume[i] = (scale * m0) / (scale * rhoRaw[i]);
}

}  // namespace

double meanTetEdge(const mesh::TetMesh& mesh) {
  double sum = 0.0;
  for (const glm::uvec4& t : mesh.tets)
    for (const auto& e : kTetEdges) sum += glm::length(mesh.position[t[e[1]]] - mesh.position[t[e[0]]]);
  return mesh.tets.empty() ? 0.0 : sum / (6.0 * double(mesh.tets.size()));
}

namespace {

// V_t and g_a: with E = [X_b - X_a, X_c - X_a, X_d - X_a], g_b, g_c, g_d are the rows of E^-1 and
// g_a = -(g_b + g_c + g_d), so sum_a X_a g_a^T = E E^-1 = I.
void tetShapeData(PointData& d, const mesh::TetMesh& mesh) {
  const std::size_t T = mesh.tets.size();
  d.tets = mesh.tets;
  d.tetVolume.assign(T, 0.0);
  d.tetGradient.assign(T, {Vec3(0.0), Vec3(0.0), Vec3(0.0), Vec3(0.0)});
  std::vector<std::uint32_t> count(d.size() + 1, 0);
  for (std::size_t t = 0; t < T; ++t) {
    const glm::uvec4 c = mesh.tets[t];
    const Vec3 a = d.restPosition[c[0]];
    const Mat3 E(d.restPosition[c[1]] - a, d.restPosition[c[2]] - a, d.restPosition[c[3]] - a);
    const Real volume = glm::determinant(E) / 6.0;
    for (int k = 0; k < 4; ++k) ++count[c[k] + 1];
    if (!(volume > 0.0)) continue;  // degenerate: no gradient, no stabilisation
    const Mat3 rows = glm::transpose(glm::inverse(E));  // column k = row k of E^-1
    d.tetVolume[t] = volume;
    d.tetGradient[t] = {-(rows[0] + rows[1] + rows[2]), rows[0], rows[1], rows[2]};
  }
  for (std::size_t p = 0; p < d.size(); ++p) count[p + 1] += count[p];
  d.pointTetOffset = count;
  d.pointTets.resize(4 * T);
  for (std::size_t t = 0; t < T; ++t)
    for (int k = 0; k < 4; ++k) d.pointTets[count[mesh.tets[t][k]]++] = std::uint32_t(4 * t + k);
}

// PointData::tetPairs from the point -> tet lists: each point's tets summed per corner q.
void tetPairData(PointData& d) {
  const std::size_t n = d.size();
  d.tetPairOffset.assign(n + 1, 0);
  d.tetPairs.clear();
  d.tetPairA.clear();
  d.tetPairC.clear();
  std::vector<std::uint32_t> corners;
  for (std::size_t p = 0; p < n; ++p) {
    corners.clear();
    for (std::uint32_t e = d.pointTetOffset[p]; e < d.pointTetOffset[p + 1]; ++e) {
      const std::uint32_t t = d.pointTets[e] / 4;
      if (!(d.tetVolume[t] > 0.0)) continue;
      for (int a = 0; a < 4; ++a) corners.push_back(d.tets[t][a]);
    }
    std::sort(corners.begin(), corners.end());
    corners.erase(std::unique(corners.begin(), corners.end()), corners.end());
    const std::size_t first = d.tetPairs.size();
    d.tetPairs.insert(d.tetPairs.end(), corners.begin(), corners.end());
    d.tetPairA.resize(d.tetPairs.size(), glm::dvec4(0.0));
    d.tetPairC.resize(d.tetPairs.size(), glm::dvec4(0.0));
    for (std::uint32_t e = d.pointTetOffset[p]; e < d.pointTetOffset[p + 1]; ++e) {
      const std::uint32_t t = d.pointTets[e] / 4, self = d.pointTets[e] % 4;
      const Real V = d.tetVolume[t];
      if (!(V > 0.0)) continue;
      const Vec3& gp = d.tetGradient[t][self];
      for (int a = 0; a < 4; ++a) {
        const auto at = std::lower_bound(corners.begin(), corners.end(), d.tets[t][a]) - corners.begin();
        const Vec3& gq = d.tetGradient[t][a];
        d.tetPairA[first + at] += glm::dvec4(V * gq, V);
        d.tetPairC[first + at] += glm::dvec4(0.25 * V * gp, V * glm::dot(gq, gp));
      }
    }
    d.tetPairOffset[p + 1] = std::uint32_t(d.tetPairs.size());
  }
}

}  // namespace

PointData initPointData(const mesh::TetMesh& mesh, Kernel kernel, double supportFactor,
                        double density, Integration integration, VolumeSource volumes) {
  validate(mesh, supportFactor, density, volumes);
  if (integration == Integration::Consistent && volumes != VolumeSource::LumpedTets)
    throw std::invalid_argument("initPointData: the consistent integration needs lumped tet volumes");
  PointData d;
  d.restPosition = mesh.position;
  d.meanEdge = mesh.tets.empty() ? pointSetSpacing(d.restPosition) : meanTetEdge(mesh);
  const mesh::Box bounds = mesh::boundingBox(d.restPosition);
  d.restDiagonal = glm::length(bounds.max - bounds.min);
  d.baseSupport = supportFactor * d.meanEdge;
  buildForward(d, kernel);
  if (volumes == VolumeSource::LumpedTets)
    lumpedVolumes(d, mesh);
  else
    kernelDensityVolumes(d, kernel, d.meanEdge, density);
  if (integration == Integration::Consistent) d.integration = correctIntegration(d, mesh, kernel);
  buildReverse(d);
  d.mass.resize(d.size());
  for (std::size_t i = 0; i < d.size(); ++i) d.mass[i] = density * d.volume[i];
  tetShapeData(d, mesh);
  buildShellPenalty(d, mesh::boundaryVertices(mesh::boundaryFaces(mesh), d.size()));
  tetPairData(d);
  return d;
}

std::vector<std::uint8_t> fixedPoints(const PointData& data, const Settings& settings) {
  std::vector<std::uint8_t> fixed(data.size(), 0);
  for (std::size_t i = 0; i < data.size(); ++i)
    for (const Box& b : settings.fixed)
      if (glm::all(glm::greaterThanEqual(data.restPosition[i], b.min)) &&
          glm::all(glm::lessThanEqual(data.restPosition[i], b.max)))
        fixed[i] = 1;
  for (std::uint32_t i : settings.fixedIndices) {
    if (i >= data.size())
      throw std::invalid_argument("Settings: fixedIndices: " + std::to_string(i) + " >= #points " +
                                  std::to_string(data.size()));
    fixed[i] = 1;
  }
  return fixed;
}

}  // namespace mfem::sim::core
