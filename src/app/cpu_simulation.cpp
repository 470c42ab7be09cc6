#include "app/cpu_simulation.h"

#include "sim/gpu/records.h"

#include <algorithm>
#include <cstdint>
#include <cmath>
#include <string>
#include <limits>

namespace mfem::app {

CpuSimulation::CpuSimulation(const mesh::TetMesh& mesh, const sim::Settings& settings, double stabilizationScale)
    : solver_(mesh, settings, 0, true, stabilizationScale) {}

void CpuSimulation::step(const sim::Settings& settings, int maxSubsteps) {
  if (!(settings == solver_.settings())) solver_.setSettings(settings);
  solver_.step(solver_.substepPlan(maxSubsteps));
  positionsUploaded_ = scalarsUploaded_ = false;
}

void CpuSimulation::reset() {
  solver_.reset();
  positionsUploaded_ = scalarsUploaded_ = false;
}

void CpuSimulation::uploadPositions() {
  const auto& x = solver_.position();
  std::vector<glm::vec4> p(x.size());
  std::transform(x.begin(), x.end(), p.begin(), [](const glm::dvec3& v) { return glm::vec4(glm::vec3(v), 1.0f); });
  if (!positions_) {
    positions_ = gl::Buffer(GLsizeiptr(p.size() * sizeof(glm::vec4)), p.data());
    positions_.label("cpu.position");
  } else {
    glNamedBufferSubData(positions_.id(), 0, positions_.size(), p.data());
  }
  positionsUploaded_ = true;
}

// Only when a frame draws the scalar: under the tet stabilisation the strain energy's share is
// computed when asked for (CpuSolver::strainEnergyDensity).
void CpuSimulation::uploadScalars() {
  const std::vector<double>& e = solver_.scalar(scalar_);  // the last strain pass's
  std::vector<float> s(e.begin(), e.end());
  if (!scalars_) {
    scalars_ = gl::Buffer(GLsizeiptr(s.size() * sizeof(float)), s.data());
    scalars_.label("cpu.pointScalar");
  } else {
    glNamedBufferSubData(scalars_.id(), 0, scalars_.size(), s.data());
  }
  scalarsUploaded_ = true;
}

const gl::Buffer& CpuSimulation::positionBuffer() {
  if (!positionsUploaded_) uploadPositions();
  return positions_;
}

render::ScalarView CpuSimulation::scalarBuffer() {
  if (!scalarsUploaded_) uploadScalars();
  return {&scalars_, 1, 0};
}

const gl::Buffer& CpuSimulation::pickRecord() {
  const auto picked = solver_.pickedPoint();
  sim::gpu::PickRecord record;  // the GPU solver's layout (sim/gpu/records.h)
  record.distanceBits = 0u;
  record.index = picked.value_or(0u);
  record.depth = float(solver_.pickDepth());
  record.found = picked ? 1u : 0u;
  record.shown = solver_.pickedShown().value_or(0u);
  if (!pickRecord_) {
    pickRecord_ = gl::Buffer(sizeof(record), &record);
    pickRecord_.label("cpu.pickRecord");
  } else {
    glNamedBufferSubData(pickRecord_.id(), 0, sizeof(record), &record);
  }
  return pickRecord_;
}

PointFields CpuSimulation::readPointFields(const std::vector<glm::dvec3>& position) {
  return pointFields(solver_.pointData().restPosition, position, solver_.scalar(PointScalar::StrainEnergy),
                     solver_.scalar(PointScalar::VonMises), solver_.scalar(PointScalar::DetF));
}

void CpuSimulation::setPointScalar(PointScalar which) {
  scalarsUploaded_ = scalarsUploaded_ && which == scalar_;
  scalar_ = which;
}

std::string CpuSimulation::stateProblem() const {
  const auto finite = [](const glm::dvec3& v) { return std::isfinite(v.x + v.y + v.z); };
  const auto& x = solver_.position();
  const auto& v = solver_.velocity();
  for (std::size_t i = 0; i < x.size(); ++i)
    if (!finite(x[i]) || !finite(v[i])) return "non-finite position or velocity at point " + std::to_string(i);
  return {};
}

Summary CpuSimulation::summary() {
  Summary s;
  s.kineticEnergy = solver_.kineticEnergy();
  const auto& x = solver_.position();
  const auto& X = solver_.pointData().restPosition;
  for (std::size_t i = 0; i < x.size(); ++i) s.maxDisplacement = std::max(s.maxDisplacement, glm::length(x[i] - X[i]));
  s.invertedTets = solver_.invertedTets();
  return s;
}

}  // namespace mfem::app
