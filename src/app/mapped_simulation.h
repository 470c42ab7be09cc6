#pragma once
// MappedSimulation: a Simulation whose points are not the rendered mesh's vertices (scene key
// simulation.points or simulation.mesh; docs/DESIGN.md section 6, Simulation resolution). It runs an inner Simulation
// (either backend) on the simulation mesh and hands the frame loop the rendered mesh's state
// through a mesh::VertexMap:
//   drawing:  positionBuffer()/scalarBuffer() map the state once per frame: the GPU backend's in one
//             compute pass (shaders/render/map_vertices.comp), no readback; the CPU backend's on
//             the host in double (mesh::mapPositions), then uploaded;
//   reading:  readPositions(), readPointFields(), summary() and (CPU backend) the folded-tet meter
//             map the inner state on the host in double, so export and the meter see the rendered
//             mesh; the GPU backend's meter counts the mapped rendered tets on the GPU after each
//             mapping and arrives through a fenced status readback, never waited for.
// Picking acts on what the user sees: the press grabs the rendered vertex nearest the ray (both
// solvers search the mapped positions: GpuSolver::pickAmong in its pick pass, CpuSolver::pickAmong
// on the host) and drags the simulation point carrying it (mesh::carrier) so that the rendered
// vertex follows the ray; the grab marker draws that vertex.
#include "app/cpu_simulation.h"
#include "app/simulation.h"
#include "gl/handles.h"
#include "gl/status_readback.h"
#include "mesh/vertex_map.h"

#include <memory>

namespace mfem::app {

class MappedSimulation final : public Simulation {
 public:
  // render: the rendered mesh (rest state), simulation: the mesh `inner` (a CpuSimulation or a
  // GpuSimulation) runs on, map: render vertices from simulation points (mesh::mapVertices).
  MappedSimulation(std::unique_ptr<Simulation> inner, const mesh::TetMesh& render, mesh::TetMesh simulation,
                   mesh::VertexMap map);
  ~MappedSimulation() override;

  const char* backendName() const override { return inner_->backendName(); }
  std::size_t pointCount() const override { return inner_->pointCount(); }
  void step(const sim::Settings& settings, int maxSubsteps) override;
  void reset() override;
  int substepsPerFrame() const override { return inner_->substepsPerFrame(); }
  sim::SubstepPlan substepPlan(int maxSubsteps) const override { return inner_->substepPlan(maxSubsteps); }
  void setPickRay(const glm::vec3& origin, const glm::vec3& dir, bool down) override;
  const gl::Buffer& positionBuffer() override;
  void setPointScalar(PointScalar which) override;
  render::ScalarView scalarBuffer() override;
  const gl::Buffer& pickRecord() override { return inner_->pickRecord(); }
  std::size_t watchdogEvents() const override { return inner_->watchdogEvents(); }
  std::optional<std::size_t> invertedTets() const override;
  std::string watchdogCause() const override { return inner_->watchdogCause(); }
  std::string stateProblem() const override { return inner_->stateProblem(); }
  void settleWatchdog() override { inner_->settleWatchdog(); }
  Summary summary() override;
  std::vector<glm::dvec3> readPositions() override;
  PointFields readPointFields(const std::vector<glm::dvec3>& position) override;
  std::size_t renderVertexCount() const override { return map_.size(); }
  double stabilizationScale() const override { return inner_->stabilizationScale(); }
  std::size_t shellPoints() const override { return inner_->shellPoints(); }

  const mesh::TetMesh& simulationMesh() const { return simulation_; }
  Simulation& inner() { return *inner_; }
  const mesh::VertexMap& map() const { return map_; }

 private:
  // The mapped buffers (both backends) and the GPU backend's passes, made on first use: a headless
  // CPU run has no GL context.
  struct Gpu {
    gl::Program program;  // the mapping pass (GPU backend)
    GLint count = -1, stride = -1, offset = -1, withScalars = -1;
    gl::Buffer points, weights, positions, scalars;
    // What the GPU backend's pick searches: the mapped positions and each vertex's carrier.
    gl::Buffer carrier;
    gl::Texture carrierView;
    // The folded meter of the GPU backend: the solver's own meter pass (shaders/sim/inverted.comp) on
    // the rendered tets and the mapped positions after each mapping, into a status block fetched
    // through a fenced readback that is never waited for.
    gl::Program meter;
    GLint meterTets = -1;
    gl::Buffer tets, status;
    gl::Texture positionView, tetView;
    std::unique_ptr<gl::StatusReadback> readback;
    std::optional<std::size_t> inverted;
  };
  void makeGpu();
  // Positions once per state, and the shown scalar only when a frame draws it (scalarBuffer()):
  // the GPU backend's in one dispatch (the scalar costs one fetch a vertex, and under the tet
  // stabilisation the strain energy's share two solver passes), the CPU backend's on the host in
  // double, uploaded.
  void mapState(bool scalars);
  void mapOnGpu(bool scalars);
  void mapOnHost(bool scalars);
  void countInverted(Gpu& g, bool request);  // polls the count in flight; request: count this state

  std::unique_ptr<Simulation> inner_;
  CpuSimulation* cpu_ = nullptr;  // inner_ when it is the CPU backend (host memory, host picking)
  std::vector<glm::uvec4> renderTets_;
  std::vector<glm::dvec3> renderRest_;
  mesh::TetMesh simulation_;
  mesh::VertexMap map_;
  std::unique_ptr<Gpu> gpu_;
  bool mapped_ = false;         // the GPU buffers hold the current state's mapped positions
  bool scalarsMapped_ = false;  // and its mapped scalar
  PointScalar scalar_ = PointScalar::StrainEnergy;
};

}  // namespace mfem::app
