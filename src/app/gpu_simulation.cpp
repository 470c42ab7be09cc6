#include "app/gpu_simulation.h"

#include "mesh/mesh_stats.h"

#include <algorithm>

namespace mfem::app {

PointFields GpuSimulation::readPointFields(const std::vector<glm::dvec3>& position) {
  return pointFields(solver_.pointData().restPosition, position,
                     solver_.readScalar(PointScalar::StrainEnergy), solver_.readScalar(PointScalar::VonMises),
                     solver_.readScalar(PointScalar::DetF));
}

Summary GpuSimulation::summary() {
  // Explicit readback (two buffers), once per simulated second of a headless run, of the state the
  // watchdog has accepted or restored.
  solver_.settleWatchdog();
  const std::vector<glm::dvec3> x = solver_.readPositions(), v = solver_.readVelocities();
  const sim::core::PointData& d = solver_.pointData();
  Summary s;
  for (std::size_t i = 0; i < x.size(); ++i) {
    s.kineticEnergy += 0.5 * d.mass[i] * glm::dot(v[i], v[i]);
    s.maxDisplacement = std::max(s.maxDisplacement, glm::length(x[i] - d.restPosition[i]));
  }
  // The GPU meter's count of the settled check; after a restore it has none yet, and the read-back
  // state is counted here instead.
  const std::optional<std::size_t> gpuCount = solver_.invertedTets();
  s.invertedTets = gpuCount ? *gpuCount : mesh::invertedTets(d.tets, x);
  return s;
}

}  // namespace mfem::app
