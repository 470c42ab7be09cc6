#include "render/preintegration.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <thread>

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

namespace {

// One transfer entry's place in psiGammaTable(size) for a given optical length: cell and weight
// along the axis (texel i at gamma = i / (size - 1), bilinear like the GPU's filter).
struct PsiAxis {
  int cell;
  double weight;
  double tau, halfExp;  // tau = a L and exp(-tau / 2)
};

PsiAxis psiAxis(double tau, int size) {
  const double x = gammaOfTau(tau) * (size - 1);
  const int cell = std::min(int(x), size - 2);
  return {cell, x - cell, tau, std::exp(-0.5 * tau)};
}

double psiFromTable(const std::vector<float>& table, int size, const PsiAxis& f, const PsiAxis& b) {
  const float* row = table.data() + std::size_t(b.cell) * std::size_t(size) + std::size_t(f.cell);
  const double low = (1.0 - f.weight) * row[0] + f.weight * row[1];
  const double high = (1.0 - f.weight) * row[size] + f.weight * row[size + 1];
  return (1.0 - b.weight) * low + b.weight * high;
}

// The mean colour of a segment whose optical length vanishes: the first-order terms of
// C_f (1 - psi) + C_b (psi - zeta) over those of 1 - zeta.
glm::dvec3 thinMeanColour(const glm::dvec3& cf, const glm::dvec3& cb, double af, double ab) {
  const double sum = af + ab;
  if (sum <= 0.0) return 0.5 * (cf + cb);
  return (cf * (2.0 * af + ab) + cb * (af + 2.0 * ab)) / (3.0 * sum);
}

// C / alpha of integrateSegment with psi from the table, except for short segments
// (tau_f + tau_b < 1e-2), where the table's interpolation error would dominate C / alpha: there psi
// and alpha come from their series (to tau^2 and tau^3; errors ~tau^3 / 24).
glm::dvec3 meanColour(const std::vector<float>& table, int size, const glm::dvec3& cf, const glm::dvec3& cb,
                      const PsiAxis& f, const PsiAxis& b) {
  const double tau = f.tau + b.tau;
  double oneMinusPsi, alpha;
  if (tau >= 1e-2) {
    oneMinusPsi = 1.0 - psiFromTable(table, size, f, b);
    alpha = 1.0 - f.halfExp * b.halfExp;
  } else {
    const double d = b.tau - f.tau;  // exponent E(t) = tau_f t + d t^2 / 2; psi = 1 - <E> + <E^2> / 2 - ...
    oneMinusPsi = f.tau / 3.0 + b.tau / 6.0 - 0.5 * (f.tau * f.tau / 3.0 + f.tau * d / 4.0 + d * d / 20.0);
    alpha = tau * (0.5 - tau * (0.125 - tau / 48.0));
  }
  return (cf * oneMinusPsi + cb * (alpha - oneMinusPsi)) / alpha;  // psi - zeta = alpha - (1 - psi)
}

}  // namespace

std::vector<glm::vec4> haptTable(const TransferFunction& transfer, const std::vector<float>& psiGamma, int psiSize,
                                 int slices) {
  std::vector<glm::vec4> table;
  fillHaptTable(transfer, psiGamma, psiSize, slices, table);
  return table;
}

void fillHaptTable(const TransferFunction& transfer, const std::vector<float>& psiGamma, int psiSize, int slices,
                   std::vector<glm::vec4>& table) {
  if (slices < 2) throw std::invalid_argument("haptTable: slices < 2");
  if (psiSize < 2 || psiGamma.size() != std::size_t(psiSize) * std::size_t(psiSize))
    throw std::invalid_argument("haptTable: psi table is not psiSize x psiSize");
  constexpr int n = TransferFunction::kSize;
  table.resize(std::size_t(slices) * n * n);
  std::array<glm::dvec3, n> colour;
  for (int i = 0; i < n; ++i) colour[i] = glm::dvec3(transfer.table[i]);
  auto fillSlice = [&](int k) {
    const double chordTau = haptSliceChord(k, slices);
    std::array<PsiAxis, n> axis;
    for (int i = 0; i < n; ++i) axis[i] = psiAxis(double(transfer.table[i].a) * chordTau, psiSize);
    glm::vec4* slice = table.data() + std::size_t(k) * n * n;
    for (int j = 0; j < n; ++j)
      for (int i = 0; i < n; ++i) {
        const double af = transfer.table[i].a, ab = transfer.table[j].a;
        const glm::dvec3 mean = axis[i].tau + axis[j].tau > 1e-12
                                    ? meanColour(psiGamma, psiSize, colour[i], colour[j], axis[i], axis[j])
                                    : thinMeanColour(colour[i], colour[j], af, ab);
        slice[std::size_t(j) * n + std::size_t(i)] = glm::vec4(glm::vec3(mean), float(0.5 * (af + ab)));
      }
  };
  // ~0.3 ms per slice and core here (into storage already touched; fresh pages cost ~2 ms more per
  // slice): the slices are shared among the cores, since a transfer edit in the viewer rebuilds the
  // table in the frame it happens.
  const int workers = std::clamp(int(std::thread::hardware_concurrency()), 1, slices);
  std::vector<std::thread> pool;
  for (int w = 1; w < workers; ++w)
    pool.emplace_back([&, w] { for (int k = w; k < slices; k += workers) fillSlice(k); });
  for (int k = 0; k < slices; k += workers) fillSlice(k);
  for (std::thread& t : pool) t.join();
}

glm::dvec4 sampleHaptTable(const std::vector<glm::vec4>& table, int slices, double sFront, double sBack,
                           double chordTau) {
  constexpr int n = TransferFunction::kSize;
  const double pos[3] = {std::clamp(sFront, 0.0, 1.0) * (n - 1), std::clamp(sBack, 0.0, 1.0) * (n - 1),
                         haptChordCoordinate(chordTau) * (slices - 1)};
  const int size[3] = {n, n, slices};
  int base[3];
  double frac[3];
  for (int d = 0; d < 3; ++d) {
    base[d] = std::min(int(pos[d]), size[d] - 2);
    frac[d] = pos[d] - base[d];
  }
  glm::dvec4 entry(0.0);
  for (int corner = 0; corner < 8; ++corner) {
    double w = 1.0;
    int at[3];
    for (int d = 0; d < 3; ++d) {
      const int up = (corner >> d) & 1;
      at[d] = base[d] + up;
      w *= up ? frac[d] : 1.0 - frac[d];
    }
    entry += w * glm::dvec4(table[(std::size_t(at[2]) * n + std::size_t(at[1])) * n + std::size_t(at[0])]);
  }
  const double alpha = 1.0 - std::exp(-entry.a * chordTau);
  return {glm::dvec3(entry) * alpha, alpha};
}

}  // namespace mfem::render
