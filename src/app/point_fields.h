#pragma once
// Per-point fields of a deformed state for export, from the solver's own rest data and kernels
// (sim::cpu::initPointData, elasticity.h): F_i = mlsGradient, E_i = greenStrain(F_i),
// S_i = hookeStress(E_i), and from those the strain energy density, von Mises and det F.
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
