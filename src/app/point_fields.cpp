#include "app/point_fields.h"

#include "sim/cpu/point_response.h"

#include <stdexcept>

namespace mfem::app {

PointFields computePointFields(const sim::cpu::PointData& data, const std::vector<glm::dvec3>& x,
                               const sim::Material& material) {
  const std::size_t n = data.size();
  if (x.size() != n) throw std::invalid_argument("computePointFields: #positions != #points");
  PointFields f;
  f.displacement.resize(n);
  f.strainEnergy.resize(n);
  f.vonMises.resize(n);
  f.detF.resize(n);
  for (std::uint32_t i = 0; i < n; ++i) {
    const sim::cpu::PointResponse r = sim::cpu::pointResponse(data, x, i, material);
    f.displacement[i] = x[i] - data.restPosition[i];
    f.strainEnergy[i] = r.energyDensity;
    f.vonMises[i] = r.vonMises;
    f.detF[i] = r.detF;
  }
  return f;
}

}  // namespace mfem::app
