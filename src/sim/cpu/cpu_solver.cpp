#include "sim/cpu/cpu_solver.h"

#include "mesh/mesh_stats.h"
#include "sim/core/point_response.h"
#include "sim/core/shell_penalty.h"
#include "sim/cpu/state_watchdog.h"
#include "sim/core/thread_pool.h"

#include <algorithm>
#include <limits>
#include <cmath>
#include <stdexcept>
#include <string>

namespace mfem::sim::cpu {

CpuSolver::CpuSolver(mesh::TetMesh mesh, Settings settings, unsigned threads, bool watchdog, double stabilizationScale)
    : mesh_(std::move(mesh)),
      settings_(std::move(settings)),
      stabilizationScale_(checkedStabilizationScale(stabilizationScale, "CpuSolver")),
      pool_(std::make_unique<ThreadPool>(threads)),
      watchdog_(watchdog ? std::make_unique<StateWatchdog>() : nullptr) {
  validateSettings(settings_);
  rebuild();
  reset();
}

CpuSolver::~CpuSolver() = default;

void CpuSolver::rebuild() {
  data_ = initPointData(mesh_, settings_.kernel, settings_.support, settings_.material.density, settings_.integration);
  data_.stabilizationScale = stabilizationScale_;
  spectrum_.invalidate();
  const std::size_t n = data_.size();
  forceMatrix_.assign(n, Mat3(0.0));
  energyDensity_.assign(n, 0.0);
  vonMises_.assign(n, 0.0);
  detF_.assign(n, 1.0);
  stretch_.assign(n, 1.0);
  previousStretch_.assign(n, 1.0);
  pointStiffening_.assign(n, 1.0);
  guardPointStiffening_.assign(n, 1.0);
  gradient_.assign(n, Mat3(1.0));
  displacement_.assign(n, Vec3(0.0));
  tetForce_.assign(n, Vec3(0.0));
  shellPrediction_.assign(data_.shellStencil.size(), Vec3(0.0));
  dragWeight_.assign(n, 0.0);
  dragActive_ = false;
  markFixed();
}

void CpuSolver::markFixed() {
  fixed_ = fixedPoints(data_, settings_);
  rows_ = stiffnessRows(data_, fixed_);
  planStiffening_.reset();
}

void CpuSolver::setSettings(const Settings& settings) {
  validateSettings(settings);
  const bool precompute = needsPrecompute(settings_, settings), restart = needsRestart(settings_, settings);
  const bool density = settings.material.density != settings_.material.density;
  settings_ = settings;
  if (precompute) {  // reset() puts the state at rest, whose stretch is 1
    rebuild();
    reset();
  } else {
    if (density)
      for (std::size_t i = 0; i < data_.size(); ++i) data_.mass[i] = settings_.material.density * data_.volume[i];
    markFixed();
    if (restart) reset();  // a new stabilisation coefficient (sim::needsRestart)
  }
  if (!settings_.drag) {
    dragActive_ = false;
    picked_.reset();
    shown_.reset();
  }
}

void CpuSolver::reset() {
  position_ = data_.restPosition;
  velocity_.assign(data_.size(), Vec3(0.0));
  std::fill(energyDensity_.begin(), energyDensity_.end(), 0.0);
  std::fill(gradient_.begin(), gradient_.end(), Mat3(1.0));  // at rest: the tet term's share is 0
  std::fill(displacement_.begin(), displacement_.end(), Vec3(0.0));
  shownEnergyCurrent_ = false;
  std::fill(vonMises_.begin(), vonMises_.end(), 0.0);
  std::fill(detF_.begin(), detF_.end(), 1.0);
  std::fill(stretch_.begin(), stretch_.end(), 1.0);
  std::fill(previousStretch_.begin(), previousStretch_.end(), 1.0);
  std::fill(pointStiffening_.begin(), pointStiffening_.end(), 1.0);
  std::fill(guardPointStiffening_.begin(), guardPointStiffening_.end(), 1.0);
  maxStretch_ = 1.0;
  guardStiffening_ = 1.0;
  planStiffening_ = 1.0;
  held_.clear();
  dragActive_ = false;
  picked_.reset();
  shown_.reset();
  buttonDown_ = false;  // a button still held grabs afresh, from the rested body (as GpuSolver::reset)
  ++restarts_;
}

void CpuSolver::setState(std::vector<Vec3> position, std::vector<Vec3> velocity) {
  if (position.size() != data_.size() || velocity.size() != data_.size())
    throw std::invalid_argument("CpuSolver::setState: expected " + std::to_string(data_.size()) + " points");
  position_ = std::move(position);
  velocity_ = std::move(velocity);
  strainPass(position_);
  // A state that did not come from the last substep: the guard counts no growth of its stretch
  // (sim::guardStretch), as the GPU's SubstepClock::forgetStretch.
  previousStretch_ = stretch_;
  guardPointStiffening_ = pointStiffening_;
}

const std::vector<double>& CpuSolver::scalar(PointScalar which) const {
  switch (which) {
    case PointScalar::StrainEnergy: return strainEnergyDensity();
    case PointScalar::VonMises: return vonMises_;
    case PointScalar::DetF: return detF_;
  }
  return energyDensity_;
}

StabilityScale CpuSolver::stabilityScale() const { return spectrum_.scale(data_, settings_, pool_.get()); }

StepPolicy CpuSolver::policy() const {
  return {settings_, settings_.substeps > 0 ? StabilityScale{} : stabilityScale()};  // a manual count needs no scale
}

double CpuSolver::stableDt() const { return StepPolicy(settings_, stabilityScale()).stableDt(stiffening()); }

int CpuSolver::substepsPerFrame() const { return policy().substepsPerFrame(stiffening(), held_); }

SubstepPlan CpuSolver::substepPlan(int maxSubsteps) const { return policy().plan(stiffening(), maxSubsteps, held_); }

double CpuSolver::stiffening() const {
  if (!planStiffening_) planStiffening_ = rowStiffening(data_, rows_, pointStiffening_, pool_.get());
  return *planStiffening_;
}

void CpuSolver::step() { step(substepPlan()); }

void CpuSolver::step(const SubstepPlan& plan) {
  // Under the automatic rule the frame re-plans after every substep: the strain pass has just
  // measured the stretch, and a hard drag can stretch a soft body several times within one frame
  // (Drag.HardPullOnASoftBodyRePlansWithinTheFrame: the planned substeps go non-finite, the re-planned
  // ones stay finite). The frame
  // still simulates plan.count * plan.dt; only the split of what is left gets finer, never coarser.
  const bool replan = settings_.substeps == 0;
  double left = plan.count * plan.dt, dt = plan.dt;
  // A user's cap binds the re-plan as it binds the plan (the viewer stays responsive in an extreme
  // state; the GPU's substep clock never runs more than plan.count either): past it, slow motion.
  const int budget = plan.cap > 0 ? std::max(plan.count, std::min(kReplanBudget * plan.count, plan.cap))
                                  : kReplanBudget * plan.count;
  substepsRun_ = 0;
  while (left > 1e-9 * plan.dt && substepsRun_ < budget) {
    const double h = std::min(dt, left);
    substep(h);
    left -= h;
    ++substepsRun_;
    if (!replan || !std::isfinite(guardStiffening_) || left <= 0.0) continue;  // a blown-up state: the watchdog's
    const StepPolicy rule = policy();
    // The per-point bound first (no gather); only where it would shorten the step, the rows' rise at
    // the stretch one more substep on, if lower, unless the frame is capped (StepPolicy::gathersRows).
    double guard = guardStiffening_;
    const double gamma = rule.rowRiseScale(rows_.largest);
    if (rule.gathersRows(plan) && std::isfinite(gamma) && rule.inFrameStableDt(guard) < dt)
      guard = std::min(guard, rowRiseStiffening(data_, rows_, guardPointStiffening_, gamma, pool_.get()));
    dt = rule.resplit(dt, left, guard);
  }
  if (replan && dt < plan.dt) {  // re-split: the next frames plan the frame's mean step
    const double planned = plan.count * plan.dt, simulated = planned - left;
    held_.hold(substepsRun_ * planned / simulated);
  } else {
    held_.endFrame();
  }
  if (watchdog_) watchdog_->check(*this);
}

std::size_t CpuSolver::watchdogEvents() const { return watchdog_ ? watchdog_->events() : 0; }

std::string CpuSolver::watchdogCause() const { return watchdog_ ? watchdog_->lastCause() : std::string(); }

void CpuSolver::step(const Settings& settings) {
  setSettings(settings);
  step();
}

Vec3 CpuSolver::dragCentroid() const {
  Vec3 c(0.0);
  Real m = 0.0;
  for (const std::uint32_t j : dragHood_) {
    const Real wm = dragWeight_[j] * data_.mass[j];
    c += wm * position_[j];
    m += wm;
  }
  return c / m;
}

void CpuSolver::setDrag(std::uint32_t point, const glm::dvec3& target, bool active) {
  if (point >= data_.size()) throw std::out_of_range("CpuSolver::setDrag: point " + std::to_string(point));
  const bool newGrab = !dragActive_ || point != dragPoint_;
  dragActive_ = active && settings_.drag;
  if (!dragActive_) return;
  dragPoint_ = point;
  dragTarget_ = target;
  std::fill(dragWeight_.begin(), dragWeight_.end(), 0.0);
  const Real h = data_.support[point];
  dragWeight_[point] = 1.0;
  dragHood_.assign(1, point);
  for (std::uint32_t e = data_.neighbourOffset[point]; e < data_.neighbourOffset[point + 1]; ++e) {
    const std::uint32_t j = data_.neighbours[e];
    dragHood_.push_back(j);
    dragWeight_[j] = dragWeight(settings_.kernel, glm::length(data_.restPosition[j] - data_.restPosition[point]), h);
  }
  if (newGrab) dragOffset_ = dragCentroid() - position_[point];
}

void CpuSolver::setPickRay(const glm::dvec3& origin, const glm::dvec3& direction, bool buttonDown) {
  if (!settings_.drag) return;
  if (!(glm::length(direction) > 0.0)) throw std::invalid_argument("CpuSolver::setPickRay: zero direction");
  const glm::dvec3 d = glm::normalize(direction);
  const bool press = buttonDown && !buttonDown_;
  buttonDown_ = buttonDown;
  if (!buttonDown) {
    if (picked_) setDrag(*picked_, position_[*picked_], false);
    picked_.reset();
    shown_.reset();
    return;
  }
  if (press) {  // the point nearest the ray, as the GPU solver's pick pass chooses
    picked_.reset();
    shown_.reset();
    const std::vector<Vec3>* searched = &position_;
    std::vector<Vec3> mapped;  // the shown vertices, when they are not the simulation points
    if (shownMap_) searched = &(mapped = mesh::mapPositions(*shownMap_, position_));
    double best = kPickRadius * data_.meanEdge;
    for (std::uint32_t v = 0; v < searched->size(); ++v) {
      const double t = glm::dot((*searched)[v] - origin, d);
      const double off = glm::length((*searched)[v] - (origin + t * d));
      if (t > 0.0 && off < best) {
        best = off;
        shown_ = v;
        pickDepth_ = t;
      }
    }
    if (shown_) {
      picked_ = shownMap_ ? mesh::carrier(*shownMap_, *shown_) : *shown_;
      pickOffset_ = position_[*picked_] - (*searched)[*shown_];  // 0 unless a carrier is dragged for its vertex
    }
  }
  if (picked_) setDrag(*picked_, origin + pickDepth_ * d + pickOffset_, true);
}

void CpuSolver::substep(double dt) {
  if (!(dt > 0.0)) throw std::invalid_argument("CpuSolver::substep: dt must be > 0");
  strainPass(position_);
  forcePass(dt);
}

void CpuSolver::strainPass(const std::vector<Vec3>& x) {
  const Real k = stabilizationModulus(settings_.material, data_);
  // The shell penalty's fits read only positions, so each chunk of the sweep runs its share of them
  // (shell points in proportion to its points) and the stabilisation needs no sweep of its own for them.
  const std::size_t n = data_.size(), shells = k > 0.0 ? data_.shellPoints.size() : 0;
  pool_->parallelFor(n, [&](std::size_t begin, std::size_t end) {
    for (auto i = std::uint32_t(begin); i < end; ++i) {
      const PointResponse r = pointResponse(data_, x, i, settings_.material);
      forceMatrix_[i] = r.forceMatrix;
      energyDensity_[i] = r.energyDensity;
      vonMises_[i] = r.vonMises;
      detF_[i] = r.detF;
      previousStretch_[i] = stretch_[i];
      stretch_[i] = r.stretch;
      // A non-finite stretch makes the state's stiffening non-finite: the rule then refuses to count.
      if (std::isfinite(r.stretch)) {
        pointStiffening_[i] = stretchStiffening(settings_.material, r.stretch);
        const Real grown = guardStretch(r.stretch, previousStretch_[i]);  // most points do not grow
        guardPointStiffening_[i] = grown > r.stretch ? stretchStiffening(settings_.material, grown) : pointStiffening_[i];
      } else {
        pointStiffening_[i] = guardPointStiffening_[i] = std::numeric_limits<Real>::infinity();
      }
      gradient_[i] = r.F;
      displacement_[i] = x[i] - data_.restPosition[i];
    }
    if (shells) shellPredictionsAt(data_, x, shells * begin / n, shells * end / n, shellPrediction_);
  });
  maxStretch_ = *std::max_element(stretch_.begin(), stretch_.end());
  guardStiffening_ = guardStiffening(rows_, pointStiffening_);
  planStiffening_.reset();  // gathered when the next plan asks
  shownEnergyCurrent_ = false;
  if (k > 0.0)
    addPredictedStabilizationForces(data_, displacement_, gradient_, k, forceMatrix_, tetForce_, shellPrediction_, pool_.get());
}

const std::vector<double>& CpuSolver::strainEnergyDensity() const {
  const Real k = stabilizationModulus(settings_.material, data_);
  if (!(k > 0.0)) return energyDensity_;
  if (!shownEnergyCurrent_) {
    shownEnergy_ = energyDensity_;
    addStabilizationEnergy(data_, displacement_, gradient_, k, shownEnergy_, pool_.get());
    shownEnergyCurrent_ = true;
  }
  return shownEnergy_;
}

void CpuSolver::forcePass(double dt) {
  // The dragged neighbourhood's centroid is read by all of it, so it is taken before any point moves.
  const Vec3 dragPull = dragActive_ ? settings_.dragStiffness * (dragTarget_ + dragOffset_ - dragCentroid()) : Vec3(0.0);
  const Real c = settings_.material.damping;
  const bool stabilized = stabilizationModulus(settings_.material, data_) > 0.0;
  pool_->parallelFor(data_.size(), [&](std::size_t begin, std::size_t end) {
    for (auto p = std::uint32_t(begin); p < end; ++p) {
      if (fixed_[p]) {
        position_[p] = data_.restPosition[p];
        velocity_[p] = Vec3(0.0);
        continue;
      }
      const Vec3 f = gatherForce(data_, forceMatrix_, p) + (stabilized ? tetForce_[p] : Vec3(0.0));
      Vec3 a = f / data_.mass[p] + settings_.gravity - c * velocity_[p];
      if (dragActive_) a += dragWeight_[p] * dragPull;
      velocity_[p] += dt * a;
      position_[p] += dt * velocity_[p];
      applyContacts(p);
    }
  });
}

void CpuSolver::applyContacts(std::uint32_t p) {
  Vec3& x = position_[p];
  Vec3& v = velocity_[p];
  if (settings_.floor && x.y < settings_.floor->y) {
    x.y = settings_.floor->y;
    const Real vn = std::min(v.y, 0.0);
    v.y -= vn;
    const Vec3 vt(v.x, 0.0, v.z);
    const Real speed = glm::length(vt);
    if (speed > 0.0) {
      const Real keep = std::max(0.0, speed - settings_.floor->friction * -vn) / speed;
      v.x *= keep;
      v.z *= keep;
    }
  }
  if (settings_.sphere) {
    const Vec3 d = x - settings_.sphere->center;
    const Real r = glm::length(d);
    if (r < settings_.sphere->radius) {
      const Vec3 n = r > 0.0 ? d / r : Vec3(0.0, 1.0, 0.0);
      x = settings_.sphere->center + settings_.sphere->radius * n;
      v -= std::min(glm::dot(v, n), 0.0) * n;
    }
  }
}

std::size_t CpuSolver::invertedTets() const { return mesh::invertedTets(data_.tets, position_); }

double CpuSolver::kineticEnergy() const {
  double e = 0.0;
  for (std::size_t i = 0; i < data_.size(); ++i) e += 0.5 * data_.mass[i] * glm::dot(velocity_[i], velocity_[i]);
  return e;
}

double CpuSolver::elasticEnergy() const {
  const std::size_t n = data_.size();
  std::vector<Mat3> F(n);
  std::vector<double> density(n);
  for (std::uint32_t i = 0; i < n; ++i) {
    const PointResponse r = pointResponse(data_, position_, i, settings_.material);
    density[i] = r.energyDensity;
    F[i] = r.F;
  }
  if (const Real k = stabilizationModulus(settings_.material, data_); k > 0.0)
    addStabilizationEnergy(data_, displacements(data_, position_), F, k, density, nullptr);
  double e = 0.0;
  for (std::uint32_t i = 0; i < n; ++i) e += data_.volume[i] * density[i];
  return e;
}

double CpuSolver::gravityEnergy() const {
  double e = 0.0;
  for (std::size_t i = 0; i < data_.size(); ++i) e -= data_.mass[i] * glm::dot(settings_.gravity, position_[i]);
  return e;
}

std::vector<Vec3> CpuSolver::internalForces() const {
  return core::internalForces(data_, position_, settings_.material, pool_.get());
}

}  // namespace mfem::sim::cpu
