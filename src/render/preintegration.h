#pragma once
// Partial pre-integration (Moreland and Angel 2004, "A Fast High Accuracy Volume Renderer for
// Unstructured Data"). Along a ray segment of length l the extinction and the emitted colour vary
// linearly from front (t = 0) to back (t = 1); tau_f = tau(front) * l and tau_b = tau(back) * l are
// dimensionless. With T(t) = exp(-(tau_f t + (tau_b - tau_f) t^2 / 2)) the transparency so far,
//   psi(tau_f, tau_b) = integral_0^1 T(t) dt,   zeta = T(1) = exp(-(tau_f + tau_b) / 2),
//   colour  C = C_f (1 - psi) + C_b (psi - zeta),   alpha = 1 - zeta   (premultiplied).
// Closed forms: tau_f = tau_b = T gives (1 - e^-T) / T; tau_f = 0 gives
//   sqrt(pi / (2 tau_b)) erf(sqrt(tau_b / 2)).
#include "render/transfer_function.h"

#include <glm/glm.hpp>

#include <algorithm>
#include <vector>

namespace mfem::render {

// psi for tau_f, tau_b >= 0 (double precision, composite Simpson on the part of [0, 1] where T is
// above e^-60, step scaled to the exponent; error below 1e-8). Infinite tau gives 0; negative or
// NaN tau throws std::invalid_argument.
double psi(double tauF, double tauB);

// Emission-absorption integral of one segment: (C, alpha), premultiplied, from the formulas above.
glm::dvec4 integrateSegment(const glm::dvec3& colourFront, const glm::dvec3& colourBack, double tauF,
                            double tauB);

// gamma = tau / (1 + tau) maps [0, inf] to [0, 1]; its inverse.
inline double gammaOfTau(double tau) { return tau / (1.0 + tau); }
inline double tauOfGamma(double gamma) { return gamma / (1.0 - gamma); }

// The 2D table the fragment shader samples: size x size floats, row-major, entry
// [j * size + i] = psi(tauOfGamma(i / (size - 1)), tauOfGamma(j / (size - 1))), i.e. x = gamma_f,
// y = gamma_b; the last row and column (gamma = 1, tau = inf) are 0. size >= 2.
std::vector<float> psiGammaTable(int size);

// The transfer function folded into the pre-integration, so that hapt.frag makes one lookup per
// fragment (Roettger, Kraus, Ertl 2000 index full pre-integration by front scalar, back scalar and
// segment length; this table does the same with the length made dimensionless). For front transfer
// entry i, back entry j (TransferFunction::kSize each, texel centres at s = i / 255) and chord
// slice k at L_k = haptSliceChord(k, slices) (L = opacityScale * |chord|, the segment's optical
// length at transfer alpha 1), entry [(k * kSize + j) * kSize + i] holds
//   rgb = C / alpha of integrateSegment(C_i, C_j, a_i L_k, a_j L_k)   (the segment's mean colour),
//   a   = (a_i + a_j) / 2                                            (its mean relative extinction).
// The shader's alpha = 1 - exp(-a L) is then exact for every L (a is bilinear in the two ends, like
// the transfer function it interpolates, and L itself is not interpolated), and the only
// interpolated quantity is the mean colour: bounded by the end colours and smooth in L. The limit
// L -> 0 (slice 0) is (C_i (2 a_i + a_j) + C_j (a_i + 2 a_j)) / (3 (a_i + a_j)); with a_i = a_j = 0
// (alpha 0, never seen) it is (C_i + C_j) / 2. psi is bilinear in `psiGamma` (psiGammaTable(psiSize)),
// as the GPU's filter sampled it when the transfer function was looked up separately, except for
// tau_f + tau_b < 1e-2, where its second-order series is used.
// slices >= 2; psiGamma.size() must be psiSize^2 (std::invalid_argument otherwise). Independent of
// opacityScale: only a new transfer function needs a new table.
//
// Slices: uniform in g = L / (L + kHaptChordScale) from L = 0 to kHaptChordMax; a longer segment
// uses the last slice's mean colour (its alpha stays exact). Measured against integrateSegment with
// exact psi over the four presets, 32 slices: worst colour error 2e-4 for L <= 100, 0.07 at L ~ 1000
// (tests/render/preintegration_test.cpp measures the table as built).
constexpr double kHaptChordScale = 10.0, kHaptChordMax = 100.0;
constexpr double kHaptChordGMax = kHaptChordMax / (kHaptChordMax + kHaptChordScale);  // g of the last slice
inline double haptChordCoordinate(double L) {  // in [0, 1]: slice k sits at k / (slices - 1)
  return std::min(L / (L + kHaptChordScale) / kHaptChordGMax, 1.0);
}
inline double haptSliceChord(int k, int slices) {
  const double g = double(k) / (slices - 1) * kHaptChordGMax;
  return kHaptChordScale * g / (1.0 - g);
}
std::vector<glm::vec4> haptTable(const TransferFunction& transfer, const std::vector<float>& psiGamma, int psiSize,
                                 int slices);
// The same into `table` (resized), reusing its storage: the renderer's rebuilds touch no new pages.
void fillHaptTable(const TransferFunction& transfer, const std::vector<float>& psiGamma, int psiSize, int slices,
                   std::vector<glm::vec4>& table);

// hapt.frag's use of the table on the CPU (tests): trilinear at the GPU's texel centres in
// (sFront, sBack, haptChordCoordinate(chordTau)) with clamp to edge, then alpha = 1 - exp(-a chordTau) and the
// premultiplied (rgb alpha, alpha). s in [0, 1] (normalised scalars), chordTau = L >= 0.
glm::dvec4 sampleHaptTable(const std::vector<glm::vec4>& table, int slices, double sFront, double sBack,
                           double chordTau);

}  // namespace mfem::render
