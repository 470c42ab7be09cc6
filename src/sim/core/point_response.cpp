#include "sim/core/point_response.h"

#include "sim/core/shell_penalty.h"
#include "sim/core/thread_pool.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

namespace mfem::sim::core {

Mat3 deformationGradient(const PointData& d, const std::vector<Vec3>& x, std::uint32_t i) {
  // F = I + sum_j (u_j - u_i) d_ij^T (Eq. 9 in the d_ij form; the GLSL twin's mlsGradientTerm),
  // summed column by column: the columns stay in registers (a 3 x 3 sum went through memory at every
  // pair, 1.4x slower out of line and 2.9x inlined; docs/DESIGN.md section 2, Gather form).
  const Vec3 ui = x[i] - d.restPosition[i];
  Vec3 c0(1.0, 0.0, 0.0), c1(0.0, 1.0, 0.0), c2(0.0, 0.0, 1.0);
  for (std::uint32_t e = d.neighbourOffset[i]; e < d.neighbourOffset[i + 1]; ++e) {
    const std::uint32_t j = d.neighbours[e];
    const Vec3 du = (x[j] - d.restPosition[j]) - ui;
    const Vec3& dij = d.dij[e];
    c0 += du * dij.x;
    c1 += du * dij.y;
    c2 += du * dij.z;
  }
  return Mat3(c0, c1, c2);
}

PointResponse pointResponse(const PointData& data, const std::vector<Vec3>& x, std::uint32_t i,
                            const Material& material) {
  return pointResponse(deformationGradient(data, x, i), data.volume[i], material.model, lameLambda(material),
                       lameMu(material), material.kv);
}

Vec3 gatherForce(const PointData& d, const std::vector<Mat3>& G, std::uint32_t p) {
  Vec3 f = G[p] * d.di[p];
  for (std::uint32_t e = d.reverseOffset[p]; e < d.reverseOffset[p + 1]; ++e)
    f += G[d.reverseNeighbours[e]] * d.dkp[e];
  return f;
}

double stabilizationModulus(const Material& m, const PointData& data) {
  return 2.0 * m.stabilization * lameMu(m) * data.stabilizationScale;
}

double coarsenedStabilizationScale(double loaded, double simulated) {
  if (!(loaded > 0.0 && std::isfinite(loaded) && simulated > 0.0 && std::isfinite(simulated)))
    throw std::invalid_argument("coarsenedStabilizationScale: spacings must be > 0 and finite");
  return std::min(1.0, loaded / simulated);
}

double checkedStabilizationScale(double scale, const char* who) {
  if (!(scale > 0.0 && scale <= 1.0))
    throw std::invalid_argument(std::string(who) + ": the stabilisation scale must be in (0, 1], got " +
                                std::to_string(scale));
  return scale;
}

std::vector<Vec3> displacements(const PointData& d, const std::vector<Vec3>& x) {
  std::vector<Vec3> u(x.size());
  for (std::size_t i = 0; i < x.size(); ++i) u[i] = x[i] - d.restPosition[i];
  return u;
}

Mat3 tetDifference(const PointData& d, const std::vector<Vec3>& u, const std::vector<Mat3>& F, std::uint32_t t) {
  const glm::uvec4 c = d.tets[t];
  Mat3 D(1.0);
  Mat3 mean(0.0);
  for (int a = 0; a < 4; ++a) {
    D += glm::outerProduct(u[c[a]], d.tetGradient[t][a]);
    mean += F[c[a]];
  }
  return d.tetVolume[t] * (D - 0.25 * mean);
}

StabilizationResponse stabilizationResponse(const PointData& d, const std::vector<Mat3>& VD, std::uint32_t p,
                                            Real k) {
  StabilizationResponse r;
  for (std::uint32_t e = d.pointTetOffset[p]; e < d.pointTetOffset[p + 1]; ++e) {
    const std::uint32_t t = d.pointTets[e] / 4, a = d.pointTets[e] % 4;
    if (!(d.tetVolume[t] > 0.0)) continue;
    const Mat3& vd = VD[t];
    r.forceMatrix += vd;
    r.tetForce += vd * d.tetGradient[t][a];
    Real squared = 0.0;
    for (int c = 0; c < 3; ++c) squared += glm::dot(vd[c], vd[c]);
    r.energy += squared / d.tetVolume[t];
  }
  r.forceMatrix *= 0.25 * k;
  r.tetForce *= -k;
  r.energy *= 0.125 * k;  // 1/4 of 1/2 k V |D|^2 = 1/2 k |VD|^2 / V
  return r;
}

void addStabilizationEnergy(const PointData& data, const std::vector<Vec3>& u, const std::vector<Mat3>& F, Real k,
                            std::vector<double>& energyDensity, ThreadPool* pool) {
  std::vector<Mat3> VD(data.tets.size());
  forEach(pool, VD.size(), [&](std::size_t begin, std::size_t end) {
    for (auto t = std::uint32_t(begin); t < end; ++t) VD[t] = tetDifference(data, u, F, t);
  });
  forEach(pool, data.size(), [&](std::size_t begin, std::size_t end) {
    for (auto p = std::uint32_t(begin); p < end; ++p)
      energyDensity[p] += stabilizationResponse(data, VD, p, k).energy / data.volume[p];
  });
  forEach(pool, data.shellPoints.size(), [&](std::size_t begin, std::size_t end) {
    for (auto r = std::uint32_t(begin); r < end; ++r) {
      const std::uint32_t i = data.shellPoints[r];
      energyDensity[i] += shellEnergy(data, u, r, k) / data.volume[i];
    }
  });
}

StabilizationResponse stabilizationForces(const PointData& d, const std::vector<Vec3>& u, const std::vector<Mat3>& F,
                                          std::uint32_t p, Real k) {
  StabilizationResponse r;
  const Vec3 up = u[p];
  for (std::uint32_t e = d.tetPairOffset[p]; e < d.tetPairOffset[p + 1]; ++e) {
    const std::uint32_t q = d.tetPairs[e];
    const glm::dvec4& A = d.tetPairA[e];
    const glm::dvec4& C = d.tetPairC[e];
    const Vec3 du = u[q] - up;
    const Mat3 Fq = F[q] - Mat3(1.0);
    r.forceMatrix += glm::outerProduct(du, Vec3(A)) - 0.25 * A.w * Fq;
    r.tetForce += C.w * du - Fq * Vec3(C);
  }
  r.forceMatrix *= 0.25 * k;
  r.tetForce *= -k;
  return r;
}

void addStabilizationForces(const PointData& data, const std::vector<Vec3>& u, const std::vector<Mat3>& F, Real k,
                            std::vector<Mat3>& G, std::vector<Vec3>& tetForce, std::vector<Vec3>& shellPrediction,
                            ThreadPool* pool) {
  shellPredictions(data, u, shellPrediction, pool);
  addPredictedStabilizationForces(data, u, F, k, G, tetForce, shellPrediction, pool);
}

void addPredictedStabilizationForces(const PointData& data, const std::vector<Vec3>& u, const std::vector<Mat3>& F,
                                     Real k, std::vector<Mat3>& G, std::vector<Vec3>& tetForce,
                                     const std::vector<Vec3>& shellPrediction, ThreadPool* pool) {
  forEach(pool, data.size(), [&](std::size_t begin, std::size_t end) {
    for (auto p = std::uint32_t(begin); p < end; ++p) {
      const StabilizationResponse r = stabilizationForces(data, u, F, p, k);
      G[p] += r.forceMatrix;
      tetForce[p] = r.tetForce + shellForce(data, u, shellPrediction, p, k);
    }
  });
}

std::vector<Vec3> internalForces(const PointData& data, const std::vector<Vec3>& x, const Material& material,
                                 ThreadPool* pool) {
  const std::size_t n = data.size();
  std::vector<Mat3> G(n), F(n);
  forEach(pool, n, [&](std::size_t begin, std::size_t end) {
    for (auto i = std::uint32_t(begin); i < end; ++i) {
      const PointResponse r = pointResponse(data, x, i, material);
      G[i] = r.forceMatrix;
      F[i] = r.F;
    }
  });
  std::vector<Vec3> tetForce(n, Vec3(0.0)), f(n);
  if (const Real k = stabilizationModulus(material, data); k > 0.0) {
    std::vector<Vec3> shellPrediction;
    addStabilizationForces(data, displacements(data, x), F, k, G, tetForce, shellPrediction, pool);
  }
  forEach(pool, n, [&](std::size_t begin, std::size_t end) {
    for (auto p = std::uint32_t(begin); p < end; ++p) f[p] = gatherForce(data, G, p) + tetForce[p];
  });
  return f;
}

}  // namespace mfem::sim::core
