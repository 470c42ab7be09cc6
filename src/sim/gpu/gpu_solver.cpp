#include "sim/gpu/gpu_solver.h"

#include "sim/core/point_response.h"
#include "sim/gpu/layout.h"
#include "sim/gpu/records.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>

namespace mfem::sim::gpu {
namespace {

bool anyFixed(const std::vector<std::uint8_t>& fixed) {
  return std::find(fixed.begin(), fixed.end(), std::uint8_t(1)) != fixed.end();
}

std::vector<glm::vec4> readVec4(const gl::Buffer& buffer, std::size_t count) {
  std::vector<glm::vec4> v(count);
  glGetNamedBufferSubData(buffer.id(), 0, GLsizeiptr(count * sizeof(glm::vec4)), v.data());
  return v;
}

std::vector<glm::vec4> toVec4(const std::vector<glm::dvec3>& v) {
  std::vector<glm::vec4> out(v.size());
  for (std::size_t i = 0; i < v.size(); ++i) out[i] = glm::vec4(glm::vec3(v[i]), 0.0f);
  return out;
}

void fillNaN(const gl::Buffer& b) {
  const float nan[4] = {std::numeric_limits<float>::quiet_NaN(), std::numeric_limits<float>::quiet_NaN(),
                        std::numeric_limits<float>::quiet_NaN(), std::numeric_limits<float>::quiet_NaN()};
  glClearNamedBufferData(b.id(), GL_RGBA32F, GL_RGBA, GL_FLOAT, nan);
}

}  // namespace

GpuSolver::GpuSolver(mesh::TetMesh mesh, Settings settings, double stabilizationScale)
    : mesh_(std::move(mesh)),
      settings_(std::move(settings)),
      stabilizationScale_(core::checkedStabilizationScale(stabilizationScale, "GpuSolver")) {
  validateSettings(settings_);
  rebuild();
}

void GpuSolver::rebuild() {
  data_ = core::initPointData(mesh_, settings_.kernel, settings_.support, settings_.material.density, settings_.integration);
  data_.stabilizationScale = stabilizationScale_;
  spectrum_.invalidate();
  fixed_ = core::fixedPoints(data_, settings_);
  static_ = uploadStaticData(data_, fixed_);
  const std::size_t n = data_.size();
  if (!ping_.position || ping_.position.size() != GLsizeiptr(n * sizeof(glm::vec4))) {
    ping_ = makePointState(n, "ping");
    pong_ = makePointState(n, "pong");
    G_ = makeForceMatrices(n);
    picker_ = std::make_unique<Picker>();
    watchdog_ = std::make_unique<Watchdog>(n, data_.tets.size(), deriveSpeedLimit());
    watchdog_->setMaterial(stiffeningMaterial(settings_.material));
    clock_ = std::make_unique<SubstepClock>(n);
    reset();
  }
  stabilization_.reset();  // its tet data belong to the old precompute
  updateStabilization();
  rebuildForcePass();
}

void GpuSolver::updateStabilization() {
  const bool on = core::stabilizationModulus(settings_.material, data_) > 0.0;
  if (on && !stabilization_) stabilization_ = std::make_unique<Stabilization>(data_, G_, shellFit_);
  if (!on) stabilization_.reset();
  const MaterialModel model = settings_.material.model;
  const bool fit = stabilization_ && stabilization_->shellFitInStrain();
  if (!strain_ || strain_->stabilized() != on || strain_->model() != model || strain_->shellFit() != fit)
    strain_ = std::make_unique<StrainPass>(on, model, fit);
}

void GpuSolver::setShellFit(ShellFit fit) {
  shellFit_ = fit;
  stabilization_.reset();
  energyPending_ = false;  // the new passes hold no STRAIN records yet
  updateStabilization();
}

void GpuSolver::rebuildForcePass() { force_ = std::make_unique<ForcePass>(settings_, anyFixed(fixed_)); }

float GpuSolver::deriveSpeedLimit() const { return float(runawaySpeedLimit(settings_, data_.restDiagonal)); }

void GpuSolver::setSettings(const Settings& settings) {
  validateSettings(settings);
  const bool precompute = needsPrecompute(settings_, settings), restart = needsRestart(settings_, settings);
  const std::vector<gl::Define> before = variantDefines(settings_, anyFixed(fixed_));
  const bool density = settings.material.density != settings_.material.density;
  settings_ = settings;
  if (precompute) {
    rebuild();
    reset();
  } else {
    std::vector<std::uint8_t> fixed = core::fixedPoints(data_, settings_);
    if (density || fixed != fixed_) {  // the only static data a setting changes without a precompute
      for (std::size_t i = 0; i < data_.size(); ++i) data_.mass[i] = settings_.material.density * data_.volume[i];
      fixed_ = std::move(fixed);
      updateMassAndFixed(static_, data_, fixed_);
    }
    updateStabilization();
    const std::vector<gl::Define> after = variantDefines(settings_, anyFixed(fixed_));
    const auto same = [](const gl::Define& a, const gl::Define& b) { return a.name == b.name; };
    if (!std::equal(before.begin(), before.end(), after.begin(), after.end(), same)) rebuildForcePass();
    if (restart) reset();  // a new stabilisation coefficient (sim::needsRestart)
  }
  watchdog_->setSpeedLimit(deriveSpeedLimit());
  watchdog_->setMaterial(stiffeningMaterial(settings_.material));
  if (!settings_.drag) dragActive_ = pickPending_ = false;
}

SubstepPlan GpuSolver::substepPlan(int maxSubsteps) const { return policy().plan(stiffening(), maxSubsteps, held_); }

void GpuSolver::updateHeldCount() {
  // The clock's fraction is a float sum over the frame's substeps: below this it shortened them.
  constexpr double kShortened = 0.999;
  if (watchdog_->cleanChecks() != seenChecks_) {
    seenChecks_ = watchdog_->cleanChecks();
    const double fraction = watchdog_->simulatedFraction();
    if (settings_.substeps == 0 && checkedCount_ > 0 && fraction < kShortened) {
      held_.hold(checkedCount_ / fraction);
      return;
    }
  }
  held_.endFrame();
}

void GpuSolver::step() { step(substepPlan()); }

void GpuSolver::step(const SubstepPlan& plan) {
  if (watchdog_->poll(ping_, static_.rest)) clock_->forgetStretch();  // a restore
  updateHeldCount();
  if (pickPending_) {
    const float radius = float(kPickRadius * data_.meanEdge);
    if (shown_.positions)
      picker_->find(*shown_.positions, shown_.count, rayOrigin_, rayDirection_, radius, shown_.carrier, &ping_.positionView);
    else
      picker_->find(ping_.positionView, GLsizei(size()), rayOrigin_, rayDirection_, radius);
  }
  pickPending_ = false;
  if (!(plan.dt > 0.0)) throw std::invalid_argument("GpuSolver::step: plan.dt must be > 0");
  const StepPolicy rule = policy();
  const bool clocked = rule.automatic();  // manual counts are never re-planned
  clock_->beginFrame(plan);
  if (clocked) {
    force_->setClockRule(plan, rule.guard());
    strain_->setClockRule(*clock_,
                          StepPolicy::gathersRows(plan) ? rule.inFrameStiffeningLimit(plan.dt)
                                                        : std::numeric_limits<double>::infinity(),
                          rule.rowRiseScale(static_.largestRow));
  }
  for (int s = 0; s < plan.count; ++s) runSubstep(plan.dt, clocked ? clock_.get() : nullptr);
  frameCount_ = clocked ? plan.count : 0;
  if (watchdog_->check(ping_, static_, &clock_->buffer())) checkedCount_ = frameCount_;
}

void GpuSolver::settleWatchdog() {
  if (watchdog_->poll(ping_, static_.rest, true)) clock_->forgetStretch();  // the check in flight may be of an older state
  if (watchdog_->check(ping_, static_, &clock_->buffer())) checkedCount_ = frameCount_;  // the clock still holds the last frame's
  if (watchdog_->poll(ping_, static_.rest, true)) clock_->forgetStretch();
}

void GpuSolver::step(const Settings& settings) {
  setSettings(settings);
  step();
}

void GpuSolver::substep(double dt) {
  if (!(dt > 0.0)) throw std::invalid_argument("GpuSolver::substep: dt must be > 0");
  runSubstep(dt, nullptr);
}

void GpuSolver::runSubstep(double dt, const SubstepClock* clock) {
  const GLsizei n = GLsizei(size());
  if (stabilization_) {
    if (strain_->shellFit()) stabilization_->bindShellFit();
    strain_->run(ping_, static_, stabilization_->strainCapture(), n, settings_.material, clock);
    stabilization_->run(core::stabilizationModulus(settings_.material, data_));
  } else {
    strain_->run(ping_, static_, G_.capture, n, settings_.material, clock);
  }
  if (clock) {
    clock->gatherRows(static_);
    clock->beforeForce();
  }
  force_->run(ping_, pong_, static_, G_, stabilization_ ? &stabilization_->tetForce() : nullptr, dragInput(), n, dt,
              settings_, clock);
  if (clock) clock->afterForce();
  std::swap(ping_, pong_);
  energyPending_ = stabilization_ != nullptr;
}

void GpuSolver::addStabilizationEnergy() const {
  if (!energyPending_ || !stabilization_) return;
  stabilization_->addEnergy(static_, core::stabilizationModulus(settings_.material, data_));
  energyPending_ = false;
}

gl::StridedFloats GpuSolver::scalarView(PointScalar which) const {
  if (which == PointScalar::StrainEnergy) addStabilizationEnergy();
  return {&G_.storage.buffer, kForceMatrixFloats, scalarFloat(which)};
}

void GpuSolver::reset() {
  glCopyNamedBufferSubData(static_.rest.id(), ping_.position.id(), 0, 0, static_.rest.size());
  const float zero[4] = {0, 0, 0, 0};
  glClearNamedBufferData(ping_.velocity.id(), GL_RGBA32F, GL_RGBA, GL_FLOAT, zero);
  glClearNamedBufferData(G_.storage.buffer.id(), GL_RGBA32F, GL_RGBA, GL_FLOAT, zero);
  // A button still held grabs afresh on the next setPickRay (a press), from the rested body: the old
  // grab's offset and depth belong to the deformed state, and renewing them would yank the rested point
  // toward a target up to half a diagonal away.
  dragActive_ = pickPending_ = buttonDown_ = false;
  watchdog_->forget();
  clock_->forgetStretch();
  energyPending_ = false;
  held_.clear();
  checkedCount_ = frameCount_ = 0;
  seenChecks_ = watchdog_->cleanChecks();
}

StabilityScale GpuSolver::stabilityScale() const { return spectrum_.scale(data_, settings_); }

StepPolicy GpuSolver::policy() const {
  return {settings_, settings_.substeps > 0 ? StabilityScale{} : stabilityScale()};  // a manual count needs no scale
}

double GpuSolver::stableDt() const { return StepPolicy(settings_, stabilityScale()).stableDt(stiffening()); }

int GpuSolver::substepsPerFrame() const { return policy().substepsPerFrame(stiffening(), held_); }

double GpuSolver::maxStretch() const { return watchdog_->measuredStretch(); }

double GpuSolver::stiffening() const { return watchdog_->measuredStiffening(); }

std::optional<std::size_t> GpuSolver::invertedTets() const { return watchdog_->invertedTets(); }

void GpuSolver::setPickRay(const glm::dvec3& origin, const glm::dvec3& direction, bool buttonDown) {
  if (!settings_.drag) return;
  if (!(glm::length(direction) > 0.0)) throw std::invalid_argument("GpuSolver::setPickRay: zero direction");
  rayOrigin_ = glm::vec3(origin);
  rayDirection_ = glm::vec3(glm::normalize(direction));
  if (buttonDown && !buttonDown_) pickPending_ = true;
  buttonDown_ = dragActive_ = buttonDown;
}

void GpuSolver::setDrag(std::uint32_t point, const glm::dvec3& target, bool active) {
  if (point >= size()) throw std::out_of_range("GpuSolver::setDrag: point " + std::to_string(point));
  const bool newGrab = !dragActive_ || point != dragPoint_;
  dragActive_ = active && settings_.drag;
  pickPending_ = false;
  if (!dragActive_) return;
  dragPoint_ = point;
  picker_->set(point, 0.0f, newGrab);  // target = origin + direction * 0
  rayOrigin_ = glm::vec3(target);
  rayDirection_ = glm::vec3(0.0f, 0.0f, -1.0f);
}

DragInput GpuSolver::dragInput() const {
  return {&picker_->view(), &picker_->record(), dragActive_, rayOrigin_, rayDirection_};
}

std::size_t GpuSolver::gpuBytes() const {
  std::size_t bytes = static_.bytes + std::size_t(G_.storage.buffer.size()) + std::size_t(picker_->record().size());
  for (const PointState* s : {&ping_, &pong_}) bytes += std::size_t(s->position.size() + s->velocity.size());
  if (stabilization_) bytes += stabilization_->bytes();
  return bytes + watchdog_->bytes() + clock_->bytes();
}

std::size_t GpuSolver::bytesPerSubstep() const {
  constexpr std::size_t kStrainPerPoint = 104, kForcePerPoint = 168, kStrainPerPair = 48, kForcePerPair = 64;
  const std::size_t pairs = data_.neighbours.size();
  const std::size_t bytes = size() * (kStrainPerPoint + kForcePerPoint) + pairs * (kStrainPerPair + kForcePerPair);
  if (!stabilization_) return bytes;
  constexpr std::size_t kStabilizedPerPoint = 216, kStabilizedPerTetPair = 116;
  // The shell penalty: SHELL_FIT reads M (30 texels) per shell point and per stencil entry q,
  // (y, W) and u_q twice (the fit, then the prediction it writes); STABILIZE reads (e, r), (y, W)
  // and z_e per gather entry.
  constexpr std::size_t kShellPerPoint = 30 * 16, kShellPerEntry = 2 * (4 + 16) + 48 + 16 + (8 + 16 + 16);
  return bytes + size() * kStabilizedPerPoint + data_.tetPairs.size() * kStabilizedPerTetPair +
         data_.shellPoints.size() * kShellPerPoint + data_.shellStencil.size() * kShellPerEntry;
}

std::vector<glm::dvec3> GpuSolver::readPositions() const {
  const std::vector<glm::vec4> v = readVec4(ping_.position, size());
  return std::vector<glm::dvec3>(v.begin(), v.end());
}

std::vector<glm::dvec3> GpuSolver::readVelocities() const {
  const std::vector<glm::vec4> v = readVec4(ping_.velocity, size());
  return std::vector<glm::dvec3>(v.begin(), v.end());
}

std::vector<glm::dmat3> GpuSolver::readForceMatrices() const {
  const std::vector<glm::vec4> g = readVec4(G_.storage.buffer, 3 * size());
  std::vector<glm::dmat3> G(size());
  for (std::size_t i = 0; i < size(); ++i)
    G[i] = glm::dmat3(glm::dvec3(g[3 * i]), glm::dvec3(g[3 * i + 1]), glm::dvec3(g[3 * i + 2]));
  return G;
}

std::vector<double> GpuSolver::readScalar(PointScalar which) const {
  if (which == PointScalar::StrainEnergy) addStabilizationEnergy();
  std::vector<float> g(kForceMatrixFloats * size());
  glGetNamedBufferSubData(G_.storage.buffer.id(), 0, GLsizeiptr(g.size() * sizeof(float)), g.data());
  std::vector<double> e(size());
  for (std::size_t i = 0; i < size(); ++i) e[i] = g[kForceMatrixFloats * i + scalarFloat(which)];
  return e;
}

std::vector<double> GpuSolver::readStrainEnergyDensity() const { return readScalar(PointScalar::StrainEnergy); }

std::vector<double> GpuSolver::readVonMises() const { return readScalar(PointScalar::VonMises); }

std::uint32_t GpuSolver::readPickedPoint() const {
  PickRecord record;
  glGetNamedBufferSubData(picker_->record().id(), 0, GLsizeiptr(kPickHitBytes), &record);
  return record.found ? record.index : layout::kPickNone;
}

void GpuSolver::setState(const std::vector<glm::dvec3>& position, const std::vector<glm::dvec3>& velocity) {
  if (position.size() != size() || velocity.size() != size())
    throw std::invalid_argument("GpuSolver::setState: expected " + std::to_string(size()) + " points");
  const std::vector<glm::vec4> x = toVec4(position), v = toVec4(velocity);
  glNamedBufferSubData(ping_.position.id(), 0, GLsizeiptr(x.size() * sizeof(glm::vec4)), x.data());
  glNamedBufferSubData(ping_.velocity.id(), 0, GLsizeiptr(v.size() * sizeof(glm::vec4)), v.data());
  clock_->forgetStretch();
  energyPending_ = false;  // pong_ no longer holds the last strain state's positions
}

void GpuSolver::poisonOutputs() const {
  fillNaN(G_.storage.buffer);
  fillNaN(pong_.position);
  fillNaN(pong_.velocity);
  if (stabilization_) stabilization_->poison();
}

}  // namespace mfem::sim::gpu
