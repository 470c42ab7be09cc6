#include "sim/cpu/point_response.h"

#include "sim/cpu/thread_pool.h"

namespace mfem::sim::cpu {

Mat3 deformationGradient(const PointData& d, const std::vector<Vec3>& x, std::uint32_t i) {
  const Vec3 ui = x[i] - d.restPosition[i];
  Mat3 F(1.0);
  for (std::uint32_t e = d.neighbourOffset[i]; e < d.neighbourOffset[i + 1]; ++e) {
    const std::uint32_t j = d.neighbours[e];
    F += mlsGradientTerm(ui, x[j] - d.restPosition[j], d.dij[e]);
  }
  return F;
}

PointResponse pointResponse(const PointData& data, const std::vector<Vec3>& x, std::uint32_t i,
                            const Material& material) {
  return pointResponse(deformationGradient(data, x, i), data.volume[i], lameLambda(material), lameMu(material),
                       material.kv);
}

Vec3 gatherForce(const PointData& d, const std::vector<Mat3>& G, std::uint32_t p) {
  Vec3 f = G[p] * d.di[p];
  for (std::uint32_t e = d.reverseOffset[p]; e < d.reverseOffset[p + 1]; ++e)
    f += G[d.reverseNeighbours[e]] * d.dkp[e];
  return f;
}

std::vector<Vec3> internalForces(const PointData& data, const std::vector<Vec3>& x, const Material& material,
                                 ThreadPool* pool) {
  const std::size_t n = data.size();
  std::vector<Mat3> G(n);
  std::vector<Vec3> f(n);
  const auto run = [&](const std::function<void(std::size_t, std::size_t)>& body) {
    if (pool) pool->parallelFor(n, body);
    else body(0, n);
  };
  run([&](std::size_t begin, std::size_t end) {
    for (auto i = std::uint32_t(begin); i < end; ++i) G[i] = pointResponse(data, x, i, material).forceMatrix;
  });
  run([&](std::size_t begin, std::size_t end) {
    for (auto p = std::uint32_t(begin); p < end; ++p) f[p] = gatherForce(data, G, p);
  });
  return f;
}

}  // namespace mfem::sim::cpu
