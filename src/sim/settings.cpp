#include "sim/settings.h"

#include <cmath>

namespace mfem::sim {

double lameLambda(const Material& m) { return m.E * m.nu / ((1.0 + m.nu) * (1.0 - 2.0 * m.nu)); }
double lameMu(const Material& m) { return m.E / (2.0 * (1.0 + m.nu)); }
double pWaveSpeed(const Material& m) {
  return std::sqrt((lameLambda(m) + 2.0 * lameMu(m)) / m.density);
}

}  // namespace mfem::sim
