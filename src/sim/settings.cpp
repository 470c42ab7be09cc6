#include "sim/settings.h"

#include <algorithm>
#include <cmath>

namespace mfem::sim {

double lameLambda(const Material& m) { return m.E * m.nu / ((1.0 + m.nu) * (1.0 - 2.0 * m.nu)); }
double lameMu(const Material& m) { return m.E / (2.0 * (1.0 + m.nu)); }
double pWaveModulus(const Material& m) { return lameLambda(m) + 2.0 * lameMu(m) + m.kv; }
double pWaveSpeed(const Material& m) { return std::sqrt(pWaveModulus(m) / m.density); }

double stableDt(const Settings& s, double minSpacing) { return s.cflSafety * minSpacing / pWaveSpeed(s.material); }

int substepsPerFrame(const Settings& s, double minSpacing) {
  if (s.substeps > 0) return s.substeps;
  return std::max(1, static_cast<int>(std::ceil(s.dt / stableDt(s, minSpacing))));
}

}  // namespace mfem::sim
