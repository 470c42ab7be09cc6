#include "sim/cpu/cpu_solver.h"

#include "sim/cpu/elasticity.h"
#include "sim/cpu/thread_pool.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

namespace mfem::sim::cpu {
namespace {

void require(bool ok, const std::string& what) {
  if (!ok) throw std::invalid_argument("Settings: " + what);
}
bool finite(const glm::dvec3& v) { return std::isfinite(v.x) && std::isfinite(v.y) && std::isfinite(v.z); }

Mat3 deformationGradient(const PointData& d, const std::vector<Vec3>& x, std::uint32_t i) {
  Mat3 F(0.0);
  for (std::uint32_t e = d.neighbourOffset[i]; e < d.neighbourOffset[i + 1]; ++e)
    F += mlsGradientTerm(x[i], x[d.neighbours[e]], d.dij[e]);
  return F;
}

// f_p = G_p d_p + sum_{(k, d_kp) in R(p)} G_k d_kp: the gather form the GPU FORCE pass uses.
Vec3 gatherForce(const PointData& d, const std::vector<Mat3>& G, std::uint32_t p) {
  Vec3 f = G[p] * d.di[p];
  for (std::uint32_t e = d.reverseOffset[p]; e < d.reverseOffset[p + 1]; ++e)
    f += G[d.reverseNeighbours[e]] * d.dkp[e];
  return f;
}

}  // namespace

void validateSettings(const Settings& s) {
  const Material& m = s.material;
  require(m.E > 0.0 && std::isfinite(m.E), "material.E must be > 0");
  require(m.nu >= 0.0 && m.nu < 0.5, "material.nu must be in [0, 0.5)");
  require(m.density > 0.0 && std::isfinite(m.density), "material.density must be > 0");
  require(m.damping >= 0.0 && std::isfinite(m.damping), "material.damping must be >= 0");
  require(m.kv >= 0.0 && std::isfinite(m.kv), "material.kv must be >= 0");
  require(s.support > 0.0 && std::isfinite(s.support), "support must be > 0");
  require(s.dt > 0.0 && std::isfinite(s.dt), "dt must be > 0");
  require(s.substeps >= 0, "substeps must be >= 0 (0 = auto)");
  require(s.cflSafety > 0.0 && std::isfinite(s.cflSafety), "cfl must be > 0");
  require(s.dragStiffness >= 0.0 && std::isfinite(s.dragStiffness), "dragStiffness must be >= 0");
  require(finite(s.gravity), "gravity must be finite");
  for (const Box& b : s.fixed)
    require(finite(b.min) && finite(b.max) && glm::all(glm::lessThanEqual(b.min, b.max)),
            "fixed box needs finite min <= max");
  if (s.floor) require(std::isfinite(s.floor->y) && s.floor->friction >= 0.0, "floor: bad y or friction");
  if (s.sphere) require(finite(s.sphere->center) && s.sphere->radius > 0.0, "sphere.radius must be > 0");
}

CpuSolver::CpuSolver(mesh::TetMesh mesh, Settings settings, unsigned threads)
    : mesh_(std::move(mesh)), settings_(std::move(settings)), pool_(std::make_unique<ThreadPool>(threads)) {
  validateSettings(settings_);
  rebuild();
  reset();
}

CpuSolver::~CpuSolver() = default;

void CpuSolver::rebuild() {
  data_ = initPointData(mesh_, settings_.kernel, settings_.support, settings_.material.density);
  const std::size_t n = data_.size();
  forceMatrix_.assign(n, Mat3(0.0));
  energyDensity_.assign(n, 0.0);
  stretch_.assign(n, 1.0);
  dragWeight_.assign(n, 0.0);
  dragActive_ = false;
  markFixed();
}

void CpuSolver::markFixed() { fixed_ = fixedPoints(data_, settings_); }

void CpuSolver::setSettings(const Settings& settings) {
  validateSettings(settings);
  const bool precompute = needsPrecompute(settings_, settings);
  const bool density = settings.material.density != settings_.material.density;
  settings_ = settings;
  if (precompute) {
    rebuild();
    reset();
  } else {
    if (density)
      for (std::size_t i = 0; i < data_.size(); ++i) data_.mass[i] = settings_.material.density * data_.volume[i];
    markFixed();
  }
  if (!settings_.drag) dragActive_ = false;
  measureStretch();
}

void CpuSolver::reset() {
  position_ = data_.restPosition;
  velocity_.assign(data_.size(), Vec3(0.0));
  std::fill(energyDensity_.begin(), energyDensity_.end(), 0.0);
  std::fill(stretch_.begin(), stretch_.end(), 1.0);
  maxStretch_ = 1.0;
  dragActive_ = false;
  ++restarts_;
}

void CpuSolver::setState(std::vector<Vec3> position, std::vector<Vec3> velocity) {
  if (position.size() != data_.size() || velocity.size() != data_.size())
    throw std::invalid_argument("CpuSolver::setState: expected " + std::to_string(data_.size()) + " points");
  position_ = std::move(position);
  velocity_ = std::move(velocity);
  measureStretch();
}

double CpuSolver::stableDt() const { return sim::stableDt(settings_, data_.minSpacing, maxStretch_); }

int CpuSolver::substepsPerFrame() const { return sim::substepsPerFrame(settings_, data_.minSpacing, maxStretch_); }

SubstepPlan CpuSolver::substepPlan(int maxSubsteps) const {
  return planSubsteps(settings_, substepsPerFrame(), maxSubsteps);
}

void CpuSolver::step() { step(substepPlan()); }

void CpuSolver::step(const SubstepPlan& plan) {
  for (int s = 0; s < plan.count; ++s) substep(plan.dt);
}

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
  const Real h = data_.support[point], w0 = kernelWeight(settings_.kernel, 0.0, h);
  dragWeight_[point] = 1.0;
  dragHood_.assign(1, point);
  for (std::uint32_t e = data_.neighbourOffset[point]; e < data_.neighbourOffset[point + 1]; ++e) {
    const std::uint32_t j = data_.neighbours[e];
    dragHood_.push_back(j);
    dragWeight_[j] = kernelWeight(settings_.kernel, glm::length(data_.restPosition[j] - data_.restPosition[point]), h) / w0;
  }
  if (newGrab) dragOffset_ = dragCentroid() - position_[point];
}

void CpuSolver::substep(double dt) {
  if (!(dt > 0.0)) throw std::invalid_argument("CpuSolver::substep: dt must be > 0");
  strainPass(position_);
  forcePass(dt);
}

void CpuSolver::strainPass(const std::vector<Vec3>& x) {
  const Real lambda = lameLambda(settings_.material), mu = lameMu(settings_.material);
  const Real kv = settings_.material.kv;
  pool_->parallelFor(data_.size(), [&](std::size_t begin, std::size_t end) {
    for (auto i = std::uint32_t(begin); i < end; ++i) {
      const Mat3 F = deformationGradient(data_, x, i);
      const Mat3 E = greenStrain(F);
      forceMatrix_[i] = forceMatrix(F, hookeStress(E, lambda, mu), data_.volume[i], kv);
      energyDensity_[i] = cpu::strainEnergyDensity(F, E, lambda, mu, kv);
      stretch_[i] = maxPrincipalStretch(F);
    }
  });
  maxStretch_ = *std::max_element(stretch_.begin(), stretch_.end());
}

void CpuSolver::measureStretch() {
  pool_->parallelFor(data_.size(), [&](std::size_t begin, std::size_t end) {
    for (auto i = std::uint32_t(begin); i < end; ++i) stretch_[i] = maxPrincipalStretch(deformationGradient(data_, position_, i));
  });
  maxStretch_ = *std::max_element(stretch_.begin(), stretch_.end());
}

void CpuSolver::forcePass(double dt) {
  // The dragged neighbourhood's centroid is read by all of it, so it is taken before any point moves.
  const Vec3 dragPull = dragActive_ ? settings_.dragStiffness * (dragTarget_ + dragOffset_ - dragCentroid()) : Vec3(0.0);
  const Real c = settings_.material.damping;
  pool_->parallelFor(data_.size(), [&](std::size_t begin, std::size_t end) {
    for (auto p = std::uint32_t(begin); p < end; ++p) {
      if (fixed_[p]) {
        position_[p] = data_.restPosition[p];
        velocity_[p] = Vec3(0.0);
        continue;
      }
      Vec3 a = gatherForce(data_, forceMatrix_, p) / data_.mass[p] + settings_.gravity - c * velocity_[p];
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

double CpuSolver::kineticEnergy() const {
  double e = 0.0;
  for (std::size_t i = 0; i < data_.size(); ++i) e += 0.5 * data_.mass[i] * glm::dot(velocity_[i], velocity_[i]);
  return e;
}

double CpuSolver::elasticEnergy() const {
  const Real lambda = lameLambda(settings_.material), mu = lameMu(settings_.material);
  double e = 0.0;
  for (std::uint32_t i = 0; i < data_.size(); ++i) {
    const Mat3 F = deformationGradient(data_, position_, i);
    e += data_.volume[i] * cpu::strainEnergyDensity(F, greenStrain(F), lambda, mu, settings_.material.kv);
  }
  return e;
}

double CpuSolver::gravityEnergy() const {
  double e = 0.0;
  for (std::size_t i = 0; i < data_.size(); ++i) e -= data_.mass[i] * glm::dot(settings_.gravity, position_[i]);
  return e;
}

std::vector<Vec3> CpuSolver::internalForces() const {
  const Real lambda = lameLambda(settings_.material), mu = lameMu(settings_.material);
  std::vector<Mat3> G(data_.size());
  for (std::uint32_t i = 0; i < data_.size(); ++i) {
    const Mat3 F = deformationGradient(data_, position_, i);
    G[i] = forceMatrix(F, hookeStress(greenStrain(F), lambda, mu), data_.volume[i], settings_.material.kv);
  }
  std::vector<Vec3> f(data_.size());
  for (std::uint32_t p = 0; p < data_.size(); ++p) f[p] = gatherForce(data_, G, p);
  return f;
}

}  // namespace mfem::sim::cpu
