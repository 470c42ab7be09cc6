#pragma once
// Partial pre-integration (Moreland and Angel 2004, "A Fast High Accuracy Volume Renderer for
// Unstructured Data"). Along a ray segment of length l the extinction and the emitted colour vary
// linearly from front (t = 0) to back (t = 1); tau_f = tau(front) * l and tau_b = tau(back) * l are
// dimensionless. With T(t) = exp(-(tau_f t + (tau_b - tau_f) t^2 / 2)) the transparency so far,
//   psi(tau_f, tau_b) = integral_0^1 T(t) dt,   zeta = T(1) = exp(-(tau_f + tau_b) / 2),
//   colour  C = C_f (1 - psi) + C_b (psi - zeta),   alpha = 1 - zeta   (premultiplied).
// Closed forms: tau_f = tau_b = T gives (1 - e^-T) / T; tau_f = 0 gives
//   sqrt(pi / (2 tau_b)) erf(sqrt(tau_b / 2)).
#include <glm/glm.hpp>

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

}  // namespace mfem::render
