#pragma once
// Shared helpers of the GPU solver tests: the paper's beam, scene settings, and comparisons of the
// GPU state with the CPU reference.
#include "../lattice.h"
#include "sim/core/settings.h"

#include <glm/glm.hpp>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string>
#include <limits>
#include <vector>

namespace mfem::test {

// A cantilever: clamped at z = 0 (the first layer of the beam), gravity -y. E = 1 MPa, nu = 0.3
// keeps the tip deflection small (~0.2 m on 1 m) so the motion stays smooth over 500 substeps.
inline sim::Settings cantileverSettings() {
  sim::Settings s;
  s.material.E = 1.0e6;
  s.material.nu = 0.3;
  s.fixed.push_back({{-1.0, -1.0, -1.0}, {1.0, 1.0, 0.01}});
  return s;
}

inline double bboxDiagonal(const std::vector<glm::dvec3>& x) {
  glm::dvec3 lo(std::numeric_limits<double>::max()), hi(-std::numeric_limits<double>::max());
  for (const glm::dvec3& p : x) lo = glm::min(lo, p), hi = glm::max(hi, p);
  return glm::length(hi - lo);
}

inline double maxDifference(const std::vector<glm::dvec3>& a, const std::vector<glm::dvec3>& b) {
  double d = 0.0;
  for (std::size_t i = 0; i < std::min(a.size(), b.size()); ++i) d = std::max(d, glm::length(a[i] - b[i]));
  return a.size() == b.size() ? d : std::numeric_limits<double>::infinity();
}

inline double maxDisplacement(const std::vector<glm::dvec3>& x, const std::vector<glm::dvec3>& rest) {
  return maxDifference(x, rest);
}

// "1.234e-06": measured differences for RecordProperty (the XML report), 4 significant digits.
inline std::string scientific(double value) {
  char text[32];
  std::snprintf(text, sizeof(text), "%.3e", value);
  return text;
}

inline bool allFinite(const std::vector<glm::dvec3>& x) {
  return std::all_of(x.begin(), x.end(), [](const glm::dvec3& p) {
    return std::isfinite(p.x) && std::isfinite(p.y) && std::isfinite(p.z);
  });
}

}  // namespace mfem::test
