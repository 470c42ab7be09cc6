#include "sim/cpu/point_response.h"

namespace mfem::sim::cpu {

Mat3 deformationGradient(const PointData& d, const std::vector<Vec3>& x, std::uint32_t i) {
  Mat3 F(0.0);
  for (std::uint32_t e = d.neighbourOffset[i]; e < d.neighbourOffset[i + 1]; ++e)
    F += mlsGradientTerm(x[i], x[d.neighbours[e]], d.dij[e]);
  return F;
}

PointResponse pointResponse(const PointData& data, const std::vector<Vec3>& x, std::uint32_t i,
                            const Material& material) {
  return pointResponse(deformationGradient(data, x, i), data.volume[i], lameLambda(material), lameMu(material),
                       material.kv);
}

}  // namespace mfem::sim::cpu
