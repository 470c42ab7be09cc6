#pragma once
// Per-point fields of a deformed state for export: the ones the solver's last strain pass computed
// (CpuSolver::scalar, GpuSolver::readScalar), so the file shows what the viewer shows and its
// energy is the solver's (the stabilisation's share included).
#include <glm/glm.hpp>

#include <vector>

namespace mfem::app {

struct PointFields {
  std::vector<glm::dvec3> displacement;   // x_i - X_i, m (world)
  std::vector<double> strainEnergy;       // J/m^3 (incl. the kv term and the stabilisation's share)
  std::vector<double> vonMises;           // Pa, of the model's stress (sim::info(model).stressName)
  std::vector<double> detF;               // 1 at rest, < 0 for an inverted neighbourhood
};

// The fields of a state from a solver's per-point scalars (#N each, as the solver computed them):
// displacement = position - restPosition. Throws std::invalid_argument on a size mismatch.
PointFields pointFields(const std::vector<glm::dvec3>& restPosition, const std::vector<glm::dvec3>& position,
                        std::vector<double> strainEnergy, std::vector<double> vonMises, std::vector<double> detF);
// Throws std::invalid_argument unless every field has `points` entries.
void checkPointFields(const PointFields& fields, std::size_t points);

}  // namespace mfem::app
