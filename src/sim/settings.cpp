#include "sim/settings.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

namespace mfem::sim {
namespace {

void require(bool ok, const std::string& what) {
  if (!ok) throw std::invalid_argument("Settings: " + what);
}
bool finite(const glm::dvec3& v) { return std::isfinite(v.x) && std::isfinite(v.y) && std::isfinite(v.z); }

}  // namespace

void validateSettings(const Settings& s) {
  const Material& m = s.material;
  require(m.E > 0.0 && std::isfinite(m.E), "material.E must be > 0");
  require(m.nu >= 0.0 && m.nu < 0.5, "material.nu must be in [0, 0.5)");
  require(m.density > 0.0 && std::isfinite(m.density), "material.density must be > 0");
  require(m.damping >= 0.0 && std::isfinite(m.damping), "material.damping must be >= 0");
  require(m.kv >= 0.0 && std::isfinite(m.kv), "material.kv must be >= 0");
  require(m.stabilization >= 0.0 && std::isfinite(m.stabilization), "material.stabilization must be >= 0");
  require(s.support > 0.0 && std::isfinite(s.support), "support must be > 0");
  require(s.dt > 0.0 && std::isfinite(s.dt), "dt must be > 0");
  require(s.substeps >= 0, "substeps must be >= 0 (0 = auto)");
  require(s.cflSafety > 0.0 && std::isfinite(s.cflSafety), "cfl must be > 0");
  require(s.spectralSafety > 0.0 && s.spectralSafety <= 1.0, "spectralSafety must be in (0, 1]");
  require(s.dragStiffness >= 0.0 && std::isfinite(s.dragStiffness), "dragStiffness must be >= 0");
  require(finite(s.gravity), "gravity must be finite");
  for (const Box& b : s.fixed)
    require(finite(b.min) && finite(b.max) && glm::all(glm::lessThanEqual(b.min, b.max)),
            "fixed box needs finite min <= max");
  if (s.floor) require(std::isfinite(s.floor->y) && s.floor->friction >= 0.0, "floor: bad y or friction");
  if (s.sphere) require(finite(s.sphere->center) && s.sphere->radius > 0.0, "sphere.radius must be > 0");
}

double lameLambda(const Material& m) { return m.E * m.nu / ((1.0 + m.nu) * (1.0 - 2.0 * m.nu)); }
double lameMu(const Material& m) { return m.E / (2.0 * (1.0 + m.nu)); }
double pWaveModulus(const Material& m) { return lameLambda(m) + 2.0 * lameMu(m) + m.kv; }
double pWaveSpeed(const Material& m) { return std::sqrt(pWaveModulus(m) / m.density); }

namespace {

// T(s) / T(1) of stretchStiffening's elastic part (settings.h), e = s^2 - 1 > 0.
double elasticStiffening(const Material& m, double e) {
  const double s = std::sqrt(1.0 + e), s4 = (1.0 + e) * (1.0 + e);
  const double jMax = s * s * s, jMin = std::pow(std::max(0.0, 1.0 - e), 1.5);
  const double lambda = lameLambda(m), mu = lameMu(m);
  switch (m.model) {
    case MaterialModel::StVK: return 1.0 + 2.5 * e;
    case MaterialModel::NeoHookean: {
      const double lam = lambda + mu, alpha = 1.0 + mu / lam;
      const double jTerm = std::max(std::abs(jMax - alpha), std::abs(alpha - jMin));
      return (mu + lam * s4 + lam * s * jTerm) / (lambda + 3.0 * mu);
    }
    case MaterialModel::Corotated: {
      const double jTerm = std::max(jMax - 1.0, 1.0 - jMin);
      return (2.0 * mu + lambda * s4 + lambda * s * jTerm) / (lambda + 2.0 * mu);
    }
  }
  return 1.0 + 2.5 * e;
}

}  // namespace

double stretchStiffening(const Material& m, double maxStretch) {
  constexpr double kRoundingSlack = 1e-9;  // F of the rest state is I up to the MLS sum's rounding
  if (!(maxStretch > 1.0 + kRoundingSlack)) return 1.0;
  const double e = maxStretch * maxStretch - 1.0;  // max_i |sigma_i^2 - 1|
  const double elastic = lameLambda(m) + 2.0 * lameMu(m);
  const double volumeChange = std::max(std::pow(1.0 + e, 1.5) - 1.0, 1.0 - std::pow(std::max(0.0, 1.0 - e), 1.5));
  const double volume = (1.0 + e) * (1.0 + e) + std::sqrt(1.0 + e) * volumeChange;
  return (elastic * elasticStiffening(m, e) + m.kv * volume) / pWaveModulus(m);
}

double stableDt(const Settings& s, const StabilityScale& scale, double maxStretch) {
  if (!std::isfinite(maxStretch))
    throw std::runtime_error("substep rule: the state is not finite (largest stretch " + std::to_string(maxStretch) +
                             "); reset the body");
  const double stiffening = stretchStiffening(s.material, maxStretch);
  if (s.substepRule == SubstepRule::Geometric)
    return s.cflSafety * scale.minSpacing / (pWaveSpeed(s.material) * std::sqrt(stiffening));
  const double omega2 = scale.restOmegaSquared * stiffening + (s.drag ? s.dragStiffness : 0.0);
  const double c = s.material.damping;
  if (!(omega2 > 0.0)) return s.dt;  // nothing oscillates (e.g. a single point): any step is stable
  return s.spectralSafety * (std::sqrt(c * c + 4.0 * omega2) - c) / omega2;
}

double inFrameStableDt(const Settings& s, const StabilityScale& scale, double maxStretch) {
  Settings limit = s;
  limit.spectralSafety = kInFrameSpectralSafety;
  return stableDt(limit, scale, maxStretch);
}

int substepsPerFrame(const Settings& s, const StabilityScale& scale, double maxStretch) {
  if (s.substeps > 0) return s.substeps;
  constexpr double kMaxCount = 1 << 30;  // an int; a runaway stretch must not overflow the conversion
  return std::max(1, static_cast<int>(std::min(std::ceil(s.dt / stableDt(s, scale, maxStretch)), kMaxCount)));
}

bool needsPrecompute(const Settings& before, const Settings& after) {
  return before.kernel != after.kernel || before.support != after.support;
}

bool needsRestart(const Settings& before, const Settings& after) {
  return needsPrecompute(before, after) || before.material.stabilization != after.material.stabilization;
}

double runawaySpeedLimit(const Settings& s, double restDiagonal) {
  const double fall = std::sqrt(2.0 * glm::length(s.gravity) * restDiagonal);
  const double drag = std::sqrt(s.dragStiffness) * restDiagonal;
  return 10.0 * (pWaveSpeed(s.material) + fall + drag);
}

std::string describeRunaway(bool nonFinite, bool tooFast, double speedLimit) {
  std::string cause;
  if (nonFinite) cause = "non-finite position or velocity";
  if (tooFast) cause += (cause.empty() ? "" : "; ") + std::string("speed above ") + std::to_string(speedLimit) + " m/s";
  return cause;
}

SubstepPlan planSubsteps(const Settings& s, int required, int maxSubsteps) {
  SubstepPlan plan;
  plan.required = std::max(1, required);
  plan.count = maxSubsteps > 0 ? std::min(plan.required, maxSubsteps) : plan.required;
  plan.dt = s.dt / plan.required;
  return plan;
}

}  // namespace mfem::sim
