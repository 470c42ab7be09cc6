#pragma once
// Simulation: the app's one handle on a solver, so the frame loop is the same for both backends.
// The solvers do the physics (sim::cpu::CpuSolver, sim::gpu::GpuSolver); this layer only adapts
// them to what the loop needs: a frame step, reset, the mouse ray, and GL buffers to draw from.
//
// Readback rule: positionBuffer()/scalarBuffer()/step()/setPickRay() never read GPU memory back.
// Only summary() (called at the 1-s marks of a headless run) and readPositions() (export, once at
// exit) read back, and they say so.
#include "app/point_fields.h"
#include "app/options.h"
#include "gl/handles.h"
#include "mesh/tet_mesh.h"
#include "render/renderer.h"
#include "sim/scene.h"
#include "sim/core/settings.h"
#include "sim/core/step_policy.h"

#include <glm/glm.hpp>

#include <memory>
#include <optional>
#include <string>
#include <vector>

namespace mfem::app {

// Which per-point scalar scalarBuffer() shows.
using PointScalar = sim::PointScalar;

struct Summary {
  double kineticEnergy = 0.0;    // J, sum 1/2 m_i |v_i|^2
  double maxDisplacement = 0.0;  // m, max_i |x_i - X_i|
  std::size_t invertedTets = 0;  // the folded-mesh meter: render tets with negative deformed volume
};

class Simulation {
 public:
  virtual ~Simulation() = default;
  virtual const char* backendName() const = 0;
  virtual std::size_t pointCount() const = 0;
  // One frame of settings.dt; settings that need a new precompute (kernel, support) redo it.
  // maxSubsteps > 0 caps the frame's substeps (sim::planSubsteps: slow motion above it, never a
  // longer substep); <= 0 runs the exact automatic count.
  virtual void step(const sim::Settings& settings, int maxSubsteps) = 0;
  virtual void reset() = 0;  // rest positions, zero velocity, drag released
  virtual int substepsPerFrame() const = 0;  // what a real-time frame needs (no cap)
  virtual sim::SubstepPlan substepPlan(int maxSubsteps) const = 0;  // the next frame's, under a cap
  // World-space mouse ray (dir normalised) and left-button state, every frame. Pressing grabs the
  // drawn vertex nearest the ray (the GPU solver finds it on the GPU), holding pulls it toward the
  // ray at the grab depth, releasing lets go. Needs settings.drag.
  virtual void setPickRay(const glm::vec3& origin, const glm::vec3& dir, bool down) = 0;
  // GL buffers of the current state: vec4 (x, y, z, 1) per point, and the chosen scalar (strain
  // energy density, J/m^3, or von Mises, Pa) per point as a view the renderer reads: the CPU
  // backend uploads #N packed floats (stride 1, offset 0; needs a current GL context), the GPU
  // backend hands out its solver's view into the force-matrix buffer (GpuSolver::scalarView).
  virtual const gl::Buffer& positionBuffer() = 0;
  // Vertices positionBuffer() holds: the rendered mesh's (pointCount() unless mapped).
  virtual std::size_t renderVertexCount() const { return pointCount(); }
  // The solver's tet-term scale (sim::core::PointData::stabilizationScale): below 1 on points
  // coarser than the rendered mesh (simulationStabilizationScale).
  virtual double stabilizationScale() const = 0;
  // Simulation points that carry the shell penalty instead of the tet term (where the body is one
  // tet thick; sim::core::PointData::shellPoints, sim/core/shell_penalty.h).
  virtual std::size_t shellPoints() const = 0;
  virtual void setPointScalar(PointScalar) {}
  virtual render::ScalarView scalarBuffer() = 0;
  // The grab for the marker (render::GrabMarker): a sim::gpu::PickRecord whose `shown` indexes
  // positionBuffer() (sim/gpu/picker.h). The GPU backend hands out its picker's record; the CPU
  // backend uploads its grab there. Never reads back.
  virtual const gl::Buffer& pickRecord() = 0;
  // Numerical watchdog (both backends, sim::runawaySpeedLimit): how many times a non-finite or
  // runaway state was restored, and why (last).
  virtual std::size_t watchdogEvents() const { return 0; }
  // The folded-mesh meter's newest value (render tets with negative deformed volume): the CPU
  // backend counts after every frame, the GPU one in its watchdog pass, read once it has arrived
  // (nothing until then). Never waits for the GPU.
  virtual std::optional<std::size_t> invertedTets() const { return std::nullopt; }
  virtual std::string watchdogCause() const { return {}; }
  // Why the current state is unusable, "" when it is fine. The CPU backend checks that every
  // position and velocity is finite (O(N), host memory; after its watchdog this holds unless a
  // restore itself failed). The GPU backend returns "": checking there is a readback, and its
  // watchdog restores a bad state instead (watchdogEvents()).
  virtual std::string stateProblem() const { return {}; }
  // GPU backend: waits until the watchdog has checked (and, when flagged, restored) the current
  // state, so watchdogEvents() includes the last frame. A stall: summary marks and run end only.
  virtual void settleWatchdog() {}
  // Explicit readback on the GPU backend: call only at summary marks. The GPU backend settles the
  // watchdog first, so the summary describes the state after any restore.
  virtual Summary summary() = 0;
  // Current positions, world m, #N. Explicit readback on the GPU backend: export only.
  virtual std::vector<glm::dvec3> readPositions() = 0;
  // The fields the solver's last strain pass computed (PointFields), for export; `position` is
  // readPositions()'s result, so the GPU backend reads the positions back once. Explicit readback
  // (of the scalars) on the GPU backend.
  virtual PointFields readPointFields(const std::vector<glm::dvec3>& position) = 0;
};

// Throws std::runtime_error (e.g. no GL 4.5 for the GPU backend, shader error with file:line) or
// std::invalid_argument for invalid settings.
// stabilizationScale: the solvers' (sim::core::PointData::stabilizationScale).
std::unique_ptr<Simulation> makeSimulation(Backend backend, const mesh::TetMesh& mesh,
                                           const sim::Settings& settings, double stabilizationScale = 1.0);
// The same on simulation points chosen apart from the rendered mesh (scene key simulation; empty:
// the overload above): resampled from the body (mesh::resampleBody) or read from points.mesh, with
// the rendered mesh following them (MappedSimulation), and the tet stabilisation scaled by
// simulationStabilizationScale. name: the scene, for error messages. Throws mesh::MeshError as well.
mesh::TetMesh simulationMesh(const mesh::TetMesh& render, const sim::SimulationPoints& points, const std::string& name);
// sim::core::coarsenedStabilizationScale of the two meshes' mean tet edges: below 1 when the
// simulation points are coarser than the rendered (loaded) mesh, else 1.
double simulationStabilizationScale(const mesh::TetMesh& render, const mesh::TetMesh& simulation);
std::unique_ptr<Simulation> makeSimulation(Backend backend, const mesh::TetMesh& render, const sim::Settings& settings,
                                           const sim::SimulationPoints& points, const std::string& name);

}  // namespace mfem::app
