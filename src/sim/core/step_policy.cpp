#include "sim/core/step_policy.h"

#include "sim/core/elasticity.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>

namespace mfem::sim {

namespace {

constexpr double kRoundingSlack = 1e-9;  // F of the rest state is I up to the MLS sum's rounding

// (M_el T(b) / T(rest) + kv V(b)) / M0: the model's elastic bound and the volume term's,
// -kv (J - 1) cof F, whose tangent (cof F : Y) cof F + (J - 1) D^2 det(F)[., Y] is at most
// cofactor^2 + largest max|J - 1| over rank-one directions (as the models' J terms).
double boundStiffening(const Material& m, const StretchBound& b) {
  const double elastic = lameLambda(m) + 2.0 * lameMu(m);
  const double volume = b.cofactor * b.cofactor + b.largest * b.jDeviation(1.0);
  return (elastic * info(m.model).elasticStiffening(lameLambda(m), lameMu(m), b) + m.kv * volume) / pWaveModulus(m);
}

}  // namespace

double stretchStiffening(const Material& m, double maxStretch) {
  if (!(maxStretch > 1.0 + kRoundingSlack)) return 1.0;
  StretchBound b;
  b.e = maxStretch * maxStretch - 1.0;  // max_i |sigma_i^2 - 1|
  b.largest = maxStretch;
  b.cofactor = maxStretch * maxStretch;
  b.jMax = std::pow(1.0 + b.e, 1.5);
  b.jMin = std::pow(std::max(0.0, 1.0 - b.e), 1.5);
  return boundStiffening(m, b);
}

double pointStiffening(const Material& m, const core::Mat3& F) {
  return pointStiffening(m, F, stretchStiffening(m, core::equivalentStretch(F)));
}

double pointStiffening(const Material& m, const core::Mat3& F, double stretch) {
  const core::StretchSquares c = core::stretchSquares(F);
  StretchBound b;
  b.e = std::max(std::abs(c.largest - 1.0), std::abs(c.smallest - 1.0));
  if (std::isnan(b.e)) return std::numeric_limits<double>::quiet_NaN();
  if (!(b.e > 2.0 * kRoundingSlack)) return 1.0;  // stretchStiffening's slack on s, on s^2 - 1
  b.largest = std::sqrt(std::max(0.0, c.largest));
  b.cofactor = std::sqrt(std::max(0.0, c.largest) * std::max(0.0, c.middle));
  {  // StVK's S = lambda tr(E) I + 2 mu E in E's principal axes, E_k = (sigma_k^2 - 1) / 2
    const double lambda = lameLambda(m), mu = lameMu(m);
    const double e1 = 0.5 * (c.largest - 1.0), e2 = 0.5 * (c.middle - 1.0), e3 = 0.5 * (c.smallest - 1.0);
    const double trace = lambda * (e1 + e2 + e3);
    b.stvkStress = std::max({std::abs(trace + 2.0 * mu * e1), std::abs(trace + 2.0 * mu * e2),
                             std::abs(trace + 2.0 * mu * e3)}) / (lambda + 2.0 * mu);
  }
  // J from the point's own up to the dilatation its largest strain allows: a point stretched one way
  // and squeezed the others (J small) can swell back within a substep faster than a substep-old
  // measurement sees, and the J terms grow with J without bound. With J alone the undamped recoil of
  // a body released from 1.6x its size gains 27x its energy in 20 frames (neo-Hookean, c = 0);
  // with this range 2.2x in the first frame and nothing after, as under the stretch bound
  // (MaterialModels.StretchedBodyRecoilsWithoutBlowingUp).
  b.jMin = glm::determinant(F);
  b.jMax = std::max(b.jMin, std::pow(1.0 + b.e, 1.5));
  if (!(b.jMin > 0.0)) return stretch;  // inverted: see the header
  return std::max({1.0, boundStiffening(m, b), stretch / kPointTrust});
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

int substepsPerFrameAt(const Settings& s, const StabilityScale& scale, double stiffening) {
  if (s.substeps > 0) return s.substeps;
  constexpr double kMaxCount = 1 << 30;  // an int; a runaway stretch must not overflow the conversion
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

SubstepPlan planSubsteps(const Settings& s, int required, int maxSubsteps) {
  SubstepPlan plan;
  plan.required = std::max(1, required);
  plan.count = maxSubsteps > 0 ? std::min(plan.required, maxSubsteps) : plan.required;
  plan.dt = s.dt / plan.required;
  plan.cap = std::max(0, maxSubsteps);
  return plan;
}

}  // namespace mfem::sim
