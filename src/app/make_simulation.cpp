#include "app/cpu_simulation.h"
#include "app/gpu_simulation.h"
#include "app/mapped_simulation.h"
#include "mesh/load_mesh.h"
#include "mesh/resample.h"
#include "sim/core/point_response.h"
#include "sim/core/precompute.h"

namespace mfem::app {

std::unique_ptr<Simulation> makeSimulation(Backend backend, const mesh::TetMesh& mesh,
                                           const sim::Settings& settings, double stabilizationScale) {
  if (backend == Backend::Cpu) return std::make_unique<CpuSimulation>(mesh, settings, stabilizationScale);
  return std::make_unique<GpuSimulation>(mesh, settings, stabilizationScale);
}

mesh::TetMesh simulationMesh(const mesh::TetMesh& render, const sim::SimulationPoints& points, const std::string& name) {
  if (!points.mesh.empty()) return mesh::loadMesh(points.mesh);
  return mesh::resampleBody(render, points.points, name);
}

double simulationStabilizationScale(const mesh::TetMesh& render, const mesh::TetMesh& simulation) {
  return sim::core::coarsenedStabilizationScale(sim::core::meanTetEdge(render), sim::core::meanTetEdge(simulation));
}

std::unique_ptr<Simulation> makeSimulation(Backend backend, const mesh::TetMesh& render, const sim::Settings& settings,
                                           const sim::SimulationPoints& points, const std::string& name) {
  if (points.empty()) return makeSimulation(backend, render, settings);
  mesh::TetMesh simulation = simulationMesh(render, points, name);
  mesh::VertexMap map = mesh::mapVertices(simulation, render);
  std::unique_ptr<Simulation> inner =
      makeSimulation(backend, simulation, settings, simulationStabilizationScale(render, simulation));
  return std::make_unique<MappedSimulation>(std::move(inner), render, std::move(simulation), std::move(map));
}

}  // namespace mfem::app
