#include "app/point_fields.h"

#include <stdexcept>
#include <string>

namespace mfem::app {

PointFields pointFields(const std::vector<glm::dvec3>& rest, const std::vector<glm::dvec3>& x,
                        std::vector<double> strainEnergy, std::vector<double> vonMises, std::vector<double> detF) {
  if (x.size() != rest.size()) throw std::invalid_argument("point fields: #positions != #rest positions");
  PointFields f{std::vector<glm::dvec3>(x.size()), std::move(strainEnergy), std::move(vonMises), std::move(detF)};
  for (std::size_t i = 0; i < x.size(); ++i) f.displacement[i] = x[i] - rest[i];
  checkPointFields(f, x.size());
  return f;
}

void checkPointFields(const PointFields& f, std::size_t n) {
  if (f.displacement.size() != n || f.strainEnergy.size() != n || f.vonMises.size() != n || f.detF.size() != n)
    throw std::invalid_argument("point fields: expected " + std::to_string(n) + " entries per field");
}

}  // namespace mfem::app
