#include "sim/core/step_policy.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>

namespace mfem::sim {

double stretchStiffening(const Material& m, double maxStretch) {
  constexpr double kRoundingSlack = 1e-9;  // F of the rest state is I up to the MLS sum's rounding
  if (!(maxStretch > 1.0 + kRoundingSlack)) return 1.0;
  const double e = maxStretch * maxStretch - 1.0;  // max_i |sigma_i^2 - 1|
  const double elastic = lameLambda(m) + 2.0 * lameMu(m);
  const double volumeChange = std::max(std::pow(1.0 + e, 1.5) - 1.0, 1.0 - std::pow(std::max(0.0, 1.0 - e), 1.5));
  const double volume = (1.0 + e) * (1.0 + e) + std::sqrt(1.0 + e) * volumeChange;
  return (elastic * info(m.model).elasticStiffening(lameLambda(m), lameMu(m), e) + m.kv * volume) / pWaveModulus(m);
}

namespace {

// The stiffening of a body stretched by maxStretch everywhere (the maxStretch forms' s).
double uniformStiffening(const Material& m, double maxStretch) {
  if (!std::isfinite(maxStretch))
    throw std::runtime_error("substep rule: the state is not finite (largest stretch " + std::to_string(maxStretch) +
                             "); reset the body");
  return stretchStiffening(m, maxStretch);
}

}  // namespace

double stableDt(const Settings& s, const StabilityScale& scale, double maxStretch) {
  return stableDtAt(s, scale, uniformStiffening(s.material, maxStretch));
}

double stableDtAt(const Settings& s, const StabilityScale& scale, double stiffening) {
  if (!std::isfinite(stiffening))
    throw std::runtime_error("substep rule: the state is not finite (stiffening " + std::to_string(stiffening) +
                             "); reset the body");
  stiffening = std::max(1.0, stiffening);
  if (s.substepRule == SubstepRule::Geometric)
    return s.cflSafety * scale.minSpacing / (pWaveSpeed(s.material) * std::sqrt(stiffening));
  const double omega2 = scale.restOmegaSquared * stiffening + (s.drag ? s.dragStiffness : 0.0);
  const double c = s.material.damping;
  if (!(omega2 > 0.0)) return s.dt;  // nothing oscillates (e.g. a single point): any step is stable
  return s.spectralSafety * (std::sqrt(c * c + 4.0 * omega2) - c) / omega2;
}

double inFrameStableDt(const Settings& s, const StabilityScale& scale, double stiffening) {
  Settings limit = s;
  limit.spectralSafety = kInFrameSpectralSafety;
  return stableDtAt(limit, scale, stiffening);
}

double inFrameStiffeningLimit(const Settings& s, const StabilityScale& scale, double dt) {
  if (!(dt > 0.0)) return std::numeric_limits<double>::infinity();
  if (s.substepRule == SubstepRule::Geometric) {
    const double r = s.cflSafety * scale.minSpacing / (pWaveSpeed(s.material) * dt);
    return r * r;
  }
  // dt = S (sqrt(c^2 + 4 w2) - c) / w2  <=>  w2 = (4 - 2 c d) / d^2, d = dt / S, S = kInFrameSpectralSafety
  const double d = dt / kInFrameSpectralSafety;
  const double omega2 = (4.0 - 2.0 * s.material.damping * d) / (d * d) - (s.drag ? s.dragStiffness : 0.0);
  if (!(scale.restOmegaSquared > 0.0)) return std::numeric_limits<double>::infinity();
  return std::max(0.0, omega2) / scale.restOmegaSquared;
}

double rowRiseScale(const Settings& s, const StabilityScale& scale, double largestRow) {
  const double gamma = pWaveModulus(s.material) * largestRow / scale.restOmegaSquared;
  if (s.substepRule == SubstepRule::Geometric || !(scale.restOmegaSquared > 0.0) || !(gamma > 0.0))
    return std::numeric_limits<double>::infinity();
  return gamma;
}

namespace {
constexpr double kMaxCount = 1 << 30;  // an int; a runaway stretch must not overflow the conversion
}  // namespace

int substepsPerFrameAt(const Settings& s, const StabilityScale& scale, double stiffening) {
  if (s.substeps > 0) return s.substeps;
  return std::max(1, static_cast<int>(std::min(std::ceil(s.dt / stableDtAt(s, scale, stiffening)), kMaxCount)));
}

int substepsPerFrame(const Settings& s, const StabilityScale& scale, double maxStretch) {
  if (s.substeps > 0) return s.substeps;
  return substepsPerFrameAt(s, scale, uniformStiffening(s.material, maxStretch));
}

StiffeningMaterial stiffeningMaterial(const Material& m) {
  return {lameLambda(m), lameMu(m), m.kv, glslId(m.model)};
}

InFrameGuard inFrameGuard(const Settings& s, const StabilityScale& scale) {
  InFrameGuard g;
  g.geometric = s.substepRule == SubstepRule::Geometric;
  g.restOmegaSquared = scale.restOmegaSquared;
  g.dragOmegaSquared = s.drag ? s.dragStiffness : 0.0;
  g.damping = s.material.damping;
  g.spectralSafety = kInFrameSpectralSafety;
  g.cflSafety = s.cflSafety;
  g.minSpacing = scale.minSpacing;
  g.pWaveSpeed = pWaveSpeed(s.material);
  return g;
}

double resplitDt(double dt, double left, double stable) {
  return stable < dt ? left / std::ceil(left / stable) : dt;
}

void HeldSubsteps::hold(double count) { count_ = static_cast<int>(std::min(std::ceil(count), kMaxCount)); }

void HeldSubsteps::endFrame() { count_ = static_cast<int>(count_ * kHeldDecay); }

SubstepPlan planSubsteps(const Settings& s, int required, int maxSubsteps) {
  SubstepPlan plan;
  plan.required = std::max(1, required);
  plan.count = maxSubsteps > 0 ? std::min(plan.required, maxSubsteps) : plan.required;
  plan.dt = s.dt / plan.required;
  plan.cap = std::max(0, maxSubsteps);
  return plan;
}

}  // namespace mfem::sim
