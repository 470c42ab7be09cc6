#pragma once
// Point-based elasticity kernels of Müller et al. 2004 ("Point Based Animation of Elastic, Plastic
// and Melting Objects"), as pure functions. shaders/common/elasticity.glsl has the same names and
// argument order (float instead of double), so the two can be read side by side.
// Frames: F maps rest offsets to deformed offsets; E, S are in the rest frame; P = F S is the first
// Piola-Kirchhoff stress (deformed x rest). Stresses in Pa, energies per rest volume in J/m^3.
#include "sim/core/precision.h"
#include "sim/core/settings.h"

namespace mfem::sim::core {

// Kernels of s = r / h, without normalisation (it cancels in d_ij, docs/DESIGN.md section 2); zero for
// s >= 1 and for s < 0. W(0) = 1 for normal and spiky; blobby peaks at 1 - e^-4.
Real kernelPoly6(Real s);   // "normal": (1 - s^2)^3, Müller et al. 2004 Eq. 6 (the poly6 of SPH)
Real kernelSpiky(Real s);   // (1 - s)^3, Müller et al. 2003 spiky kernel shape
Real kernelBlobby(Real s);  // exp(-4 s^2) - exp(-4): truncated Gaussian blob, our definition (the
                            // paper's formula was lost); continuous at s = 1, smooth inside
// Dispatch on the kernel choice; r >= 0 and h > 0 in metres.
Real kernelWeight(Kernel kernel, Real r, Real h);
// The drag spring's weight of a point at rest distance r from the grabbed one (Settings::dragStiffness):
// W(r, h) / W(0, h), so the grabbed point has 1 and the weight falls to 0 at the support h.
Real dragWeight(Kernel kernel, Real r, Real h);
// Constant c with integral over the ball of c W(r/h) dV = 1, i.e. c = 1 / (h^3 * 4 pi int_0^1 W s^2 ds),
// 1/m^3. Only the kernel-density volume estimate needs it.
Real kernelNormalisation(Kernel kernel, Real h);

// Green-St Venant strain E = 1/2 (F^T F - I), Eq. 2 with the textbook 1/2.
Mat3 greenStrain(const Mat3& F);
// St Venant-Kirchhoff second Piola-Kirchhoff stress S = lambda tr(E) I + 2 mu E (tensor form,
// isotropic; Eq. 3 written with Lamé parameters), Pa.
Mat3 hookeStress(const Mat3& E, Real lambda, Real mu);
// Cofactor matrix of F, columns (c1 x c2, c2 x c0, c0 x c1) for the columns c0, c1, c2 of F;
// equals det(F) F^-T and d det(F) / dF (Eq. 12's derivative).
Mat3 cofactor(const Mat3& F);
// Force matrix G_i = -V_i P - kv V_i (det F - 1) cof(F) (Eqs. 10-14 with P the model's first
// Piola-Kirchhoff stress, the volume term for every model): point i pushes neighbour j with G_i d_ij
// and itself with G_i d_i. P in Pa, volume in m^3, kv in Pa; result in N*m (times d: N).
Mat3 forceMatrix(const Mat3& F, const Mat3& P, Real volume, Real kv);
// St Venant-Kirchhoff energy density mu E:E + lambda/2 tr(E)^2 of the Green strain E, J/m^3 (Eq. 4).
Real stvkEnergyDensity(const Mat3& E, Real lambda, Real mu);
// The volume term's energy density kv/2 (det F - 1)^2, J/m^3 (Eq. 11), added to every model's.
Real volumeEnergyDensity(const Mat3& F, Real kv);

// Stable neo-Hookean (Smith, de Goes, Kim 2018, "Stable Neo-Hookean Flesh Simulation", the form
// without the log term), from the Lamé lambda, mu of E and nu: with mu_n = mu, lam = lambda + mu and
// alpha = 1 + mu_n / lam (their Lamé matching, so it linearises to lambda, mu at rest),
//   P = mu_n F + lam (J - alpha) cof(F),  J = det F,   Pa;
//   psi = mu_n/2 (I_C - 3) + lam/2 (J - alpha)^2 - mu_n^2 / (2 lam)
//       = mu_n/2 (I_C - 3) - mu_n (J - 1) + lam/2 (J - 1)^2,  I_C = |F|^2,   J/m^3
// (the constant makes the rest energy 0; P is its derivative, and P(I) = mu_n I - mu_n I = 0). Defined
// and restoring for J <= 0: P pushes J back toward alpha.
Mat3 neoHookeanStress(const Mat3& F, Real lambda, Real mu);
Real neoHookeanEnergyDensity(const Mat3& F, Real lambda, Real mu);
// The rotation R of the polar decomposition F = R S, proper (det R = 1) even for det F <= 0: the
// rotation that maximises tr(R^T F), i.e. U diag(1, 1, det(U V^T)) V^T of the SVD F = U Sigma V^T
// (the sign convention of Stomakhin et al. 2012 and Müller et al. 2016). Closed-form-ish and the
// same in float: Horn's (1987) unit quaternion q = (v, w) is the dominant eigenvector of the
// symmetric 4x4 N(F) with q^T N q = tr(R(q)^T F), shifted by c = |F| / sqrt(3) (>= the smallest
// singular value, so the sought eigenvalue leads in magnitude even when det F < 0), found by
// at most kRotationSquarings normalised squarings of N + c I (its spectrum's ratio r goes to r^256;
// they stop once the trace-1 iterate is rank one to kRotationRankOne, after 1-3 at moderate strain)
// and one last power step. r = 0 at F = I (any rotation); accuracy measured in
// Elasticity.PolarRotationMatchesSvd. Where the rotation is not unique (two singular values summing
// to 0 under the sign fix, e.g. a mirror F = diag(-1, 1, 1)) it returns one of the maximisers.
inline constexpr int kRotationSquarings = 8;
// Stopping at t = sum p_i^2 > 1 - eps leaves p_2 / p_1 ~ (eps / 2)^2 after that squaring.
inline constexpr Real kRotationRankOne = 1e-8;  // double: (5e-9)^2 ~ 2.5e-17; the GLSL twin stops at 1e-4
Mat3 polarRotation(const Mat3& F);
// Fixed corotated (Stomakhin et al. 2012, "Energetically Consistent Invertible Elasticity"), Lamé
// lambda, mu, R = polarRotation(F):
//   P = 2 mu (F - R) + lambda (J - 1) cof(F),  Pa;   psi = mu |F - R|^2 + lambda/2 (J - 1)^2,  J/m^3.
// Defined and restoring for J <= 0 (the sign-fixed R keeps F - R pointing back to a rotation).
Mat3 corotatedStress(const Mat3& F, const Mat3& R, Real lambda, Real mu);
Real corotatedEnergyDensity(const Mat3& F, const Mat3& R, Real lambda, Real mu);
// Von Mises equivalent of a symmetric stress tensor, sqrt(3/2 s:s) with s its deviator, Pa.
// The solver passes PointResponse::stress (S for StVK, the Kirchhoff tau for the others; both equal
// Cauchy at small strain).
Real vonMises(const Mat3& stress);
// How far F is from a rotation, as the substep rule reads it (sim::stretchStiffening):
// sqrt(1 + max_i |sigma_i^2 - 1|) over the singular values sigma_i of F (eigenvalues of F^T F,
// closed form): the largest principal stretch when F stretches most, sqrt(2 - sigma_min^2) when
// it compresses more than it stretches (StVK's stress, and so its geometric stiffness, grows under
// either); 1 for any rotation.
Real equivalentStretch(const Mat3& F);

// Everything one point's F gives (Eqs. 2-14), computed once: the only caller of the stress and
// energy functions above outside their tests.
struct PointResponse {
  Mat3 F{1.0};            // deformation gradient (rest -> deformed)
  // The stress von Mises is taken of, Pa: StVK's second Piola-Kirchhoff S (rest frame, as the paper);
  // neo-Hookean and corotated: the Kirchhoff stress tau = P F^T (deformed frame, J times Cauchy;
  // symmetric for isotropic models and, unlike Cauchy = tau / J, defined under inversion J <= 0).
  Mat3 stress{0.0};
  Mat3 forceMatrix{0.0};  // G_i, N m (G_i d_ij is the force on neighbour j)
  Real energyDensity = 0.0;  // strain energy density of the model incl. the kv term, J/m^3
  Real vonMises = 0.0;       // von Mises of stress, Pa
  Real detF = 1.0;           // volume ratio (< 0: inverted neighbourhood)
  Real stretch = 1.0;        // equivalentStretch(F)
};
// F: the point's deformation gradient; volume V_i (m^3); the model; Lamé lambda, mu and kv (Pa).
PointResponse pointResponse(const Mat3& F, Real volume, MaterialModel model, Real lambda, Real mu, Real kv);

}  // namespace mfem::sim::core
