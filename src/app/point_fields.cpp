#include "app/point_fields.h"

#include "sim/cpu/elasticity.h"

#include <stdexcept>

namespace mfem::app {

PointFields computePointFields(const sim::cpu::PointData& data, const std::vector<glm::dvec3>& x,
                               const sim::Material& material) {
  using namespace sim::cpu;
  const std::size_t n = data.size();
  if (x.size() != n) throw std::invalid_argument("computePointFields: #positions != #points");
  const Real lambda = sim::lameLambda(material), mu = sim::lameMu(material);
  PointFields f;
  f.displacement.resize(n);
  f.strainEnergy.resize(n);
  f.vonMises.resize(n);
  f.detF.resize(n);
  std::vector<Vec3> xj, dij;
  for (std::size_t i = 0; i < n; ++i) {
    xj.clear();
    dij.clear();
    for (std::uint32_t e = data.neighbourOffset[i]; e < data.neighbourOffset[i + 1]; ++e) {
      xj.push_back(x[data.neighbours[e]]);
      dij.push_back(data.dij[e]);
    }
    const Mat3 F = mlsGradient(x[i], xj.data(), dij.data(), int(xj.size()));
    const Mat3 E = greenStrain(F);
    f.displacement[i] = x[i] - data.restPosition[i];
    f.strainEnergy[i] = strainEnergyDensity(F, E, lambda, mu, material.kv);
    f.vonMises[i] = vonMises(hookeStress(E, lambda, mu));
    f.detF[i] = glm::determinant(F);
  }
  return f;
}

}  // namespace mfem::app
