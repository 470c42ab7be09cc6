#include "app/summary.h"

#include <cmath>
#include <cstdio>

namespace mfem::app {

std::string summaryLine(double time, int frame, int substeps, const Summary& s) {
  char line[200];
  std::snprintf(line, sizeof line, "t=%.2f s  frame %d  substeps %d  kinetic %.3e J  max|u| %.3e m  inverted tets %zu",
                time, frame, substeps, s.kineticEnergy, s.maxDisplacement, s.invertedTets);
  return line;
}

bool crossesSecond(double previous, double current) {
  // Frame times are sums of dt = 1/60 s, so 1.0 may arrive as 0.99999...: a small slack.
  constexpr double kSlack = 1e-9;
  return std::floor(current + kSlack) > std::floor(previous + kSlack);
}

}  // namespace mfem::app
