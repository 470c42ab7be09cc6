#include "render/preintegration.h"

#include <cmath>
#include <limits>
#include <stdexcept>

namespace mfem::render {

namespace {

constexpr double kCutoffExponent = 60.0;  // e^-60 ~ 1e-26: the rest of the integral is negligible
// Simpson intervals per unit of the exponent's total rise (>= 64 in all): the step times the
// exponent's slope stays below ~1/32, so the relative error is below ~1e-8.
constexpr int kIntervalsPerUnit = 64;

double exponentAt(double tauF, double tauB, double t) { return tauF * t + 0.5 * (tauB - tauF) * t * t; }

// Where the (monotone) exponent reaches the cut-off, or 1 when it never does on [0, 1].
double integrationEnd(double tauF, double tauB) {
  if (exponentAt(tauF, tauB, 1.0) <= kCutoffExponent) return 1.0;
  double lo = 0.0, hi = 1.0;
  for (int i = 0; i < 60; ++i) {
    const double mid = 0.5 * (lo + hi);
    (exponentAt(tauF, tauB, mid) > kCutoffExponent ? hi : lo) = mid;
  }
  return hi;
}

}  // namespace

double psi(double tauF, double tauB) {
  if (!(tauF >= 0.0) || !(tauB >= 0.0)) throw std::invalid_argument("psi: negative or NaN tau");
  if (std::isinf(tauF) || std::isinf(tauB)) return 0.0;
  const double end = integrationEnd(tauF, tauB);
  const int intervals = 2 * kIntervalsPerUnit * (1 + int(exponentAt(tauF, tauB, end)));
  const double h = end / intervals;
  double sum = 1.0 + std::exp(-exponentAt(tauF, tauB, end));
  for (int k = 1; k < intervals; ++k)
    sum += (k % 2 ? 4.0 : 2.0) * std::exp(-exponentAt(tauF, tauB, k * h));
  return sum * h / 3.0;
}

glm::dvec4 integrateSegment(const glm::dvec3& colourFront, const glm::dvec3& colourBack, double tauF,
                            double tauB) {
  const double p = psi(tauF, tauB);
  const double zeta = std::exp(-0.5 * (tauF + tauB));
  return {colourFront * (1.0 - p) + colourBack * (p - zeta), 1.0 - zeta};
}

std::vector<float> psiGammaTable(int size) {
  if (size < 2) throw std::invalid_argument("psiGammaTable: size < 2");
  std::vector<float> table(std::size_t(size) * std::size_t(size));
  auto tauAt = [size](int i) {
    return i == size - 1 ? std::numeric_limits<double>::infinity() : tauOfGamma(double(i) / (size - 1));
  };
  for (int j = 0; j < size; ++j)
    for (int i = 0; i < size; ++i) table[std::size_t(j) * std::size_t(size) + std::size_t(i)] = float(psi(tauAt(i), tauAt(j)));
  return table;
}

}  // namespace mfem::render
