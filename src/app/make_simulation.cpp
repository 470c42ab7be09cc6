#include "app/cpu_simulation.h"
#ifdef MFEM_APP_GPU
#include "app/gpu_simulation.h"
#endif

#include <stdexcept>

namespace mfem::app {

std::unique_ptr<Simulation> makeSimulation(Backend backend, const mesh::TetMesh& mesh,
                                           const sim::Settings& settings) {
  if (backend == Backend::Cpu) return std::make_unique<CpuSimulation>(mesh, settings);
#ifdef MFEM_APP_GPU
  return std::make_unique<GpuSimulation>(mesh, settings);
#else
  throw std::runtime_error("--backend gpu: the GPU solver is not built yet (use --backend cpu)");
#endif
}

}  // namespace mfem::app
