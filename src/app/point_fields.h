#pragma once
// Per-point fields of a deformed state for export, from the solver's own rest data and point
// response (sim::cpu::initPointData, sim::cpu::pointResponse): the strain energy density, von Mises
// and det F the solvers compute.
#include "sim/cpu/precompute.h"
#include "sim/settings.h"

#include <vector>

namespace mfem::app {

struct PointFields {
  std::vector<glm::dvec3> displacement;   // x_i - X_i, m (world)
  std::vector<double> strainEnergy;       // J/m^3 (incl. the kv volume term)
  std::vector<double> vonMises;           // Pa, of the second Piola-Kirchhoff stress
  std::vector<double> detF;               // 1 at rest, < 0 for an inverted neighbourhood
};

// position: #N deformed positions (world, m), N = data.size(); throws std::invalid_argument otherwise.
PointFields computePointFields(const sim::cpu::PointData& data, const std::vector<glm::dvec3>& position,
                               const sim::Material& material);

}  // namespace mfem::app
