#include "app/cpu_simulation.h"
#include "app/gpu_simulation.h"

namespace mfem::app {

std::unique_ptr<Simulation> makeSimulation(Backend backend, const mesh::TetMesh& mesh,
                                           const sim::Settings& settings) {
  if (backend == Backend::Cpu) return std::make_unique<CpuSimulation>(mesh, settings);
  return std::make_unique<GpuSimulation>(mesh, settings);
}

}  // namespace mfem::app
