#include "app/session.h"

#include "render/mesh_features.h"

namespace mfem::app {

Session openSession(const std::filesystem::path& file, Backend backend, const std::vector<std::string>& overrides) {
  Session s;
  s.input = openInput(file, overrides);
  s.simulation = makeSimulation(backend, s.input.mesh, s.input.scene.settings, s.input.scene.simulation,
                                s.input.source.string());
  s.renderer = std::make_unique<render::Renderer>(s.input.mesh);
  s.marker = std::make_unique<render::GrabMarker>();
  return s;
}

void simulateFrame(Simulation& simulation, const sim::Settings& settings, int maxSubsteps, const InputController& input,
                   bool advance) {
  const Ray ray = input.cursorRay();
  simulation.setPickRay(ray.origin, ray.dir, input.dragging());
  if (advance) simulation.step(settings, maxSubsteps);
}

void drawFrame(Session& session, const render::Camera& camera, const ViewerState& state, const InputController* input) {
  Simulation& sim = *session.simulation;
  const bool simulationScalar = state.scalar == ScalarChoice::StrainEnergy || state.scalar == ScalarChoice::VonMises;
  sim.setPointScalar(state.scalar == ScalarChoice::VonMises ? PointScalar::VonMises : PointScalar::StrainEnergy);
  if (simulationScalar)
    session.renderer->draw(camera, sim.positionBuffer(), sim.scalarBuffer(), state.render);
  else
    session.renderer->draw(camera, sim.positionBuffer(), state.render);
  if (input && input->dragging() && session.marker) {
    const Ray ray = input->cursorRay();
    session.marker->draw(camera, sim.positionBuffer(), sim.pickRecord(), ray.origin, ray.dir);
  }
}

std::pair<glm::vec3, glm::vec3> sceneBounds(const Session& session) {
  auto [lo, hi] = render::restBounds(session.input.mesh);
  if (const auto& floor = session.input.scene.settings.floor) lo.y = std::min(lo.y, float(floor->y));
  return {lo, hi};
}

}  // namespace mfem::app
