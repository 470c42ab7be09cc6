#include "sim/core/settings.h"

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

bool needsPrecompute(const Settings& before, const Settings& after) {
  return before.kernel != after.kernel || before.support != after.support || before.integration != after.integration;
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

}  // namespace mfem::sim
