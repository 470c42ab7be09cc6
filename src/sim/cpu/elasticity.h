#pragma once
// Point-based elasticity kernels of Müller et al. 2004 ("Point Based Animation of Elastic, Plastic
// and Melting Objects"), as pure functions. shaders/common/elasticity.glsl has the same names and
// argument order (float instead of double), so the two can be read side by side.
// Frames: F maps rest offsets to deformed offsets; E, S are in the rest frame; P = F S is the first
// Piola-Kirchhoff stress (deformed x rest). Stresses in Pa, energies per rest volume in J/m^3.
#include "sim/cpu/precision.h"
#include "sim/settings.h"

namespace mfem::sim::cpu {

// Kernels of s = r / h, without normalisation (it cancels in d_ij, docs/DESIGN.md section 2); zero for
// s >= 1 and for s < 0. W(0) = 1 for normal and spiky; blobby peaks at 1 - e^-4.
Real kernelPoly6(Real s);   // "normal": (1 - s^2)^3, Müller et al. 2004 Eq. 6 (the poly6 of SPH)
Real kernelSpiky(Real s);   // (1 - s)^3, Müller et al. 2003 spiky kernel shape
Real kernelBlobby(Real s);  // exp(-4 s^2) - exp(-4): truncated Gaussian blob, our definition (the
                            // seed's formula was lost); continuous at s = 1, smooth inside
// Dispatch on the kernel choice; r >= 0 and h > 0 in metres.
Real kernelWeight(Kernel kernel, Real r, Real h);
// The drag spring's weight of a point at rest distance r from the grabbed one (Settings::dragStiffness):
// W(r, h) / W(0, h), so the grabbed point has 1 and the weight falls to 0 at the support h.
Real dragWeight(Kernel kernel, Real r, Real h);
// Constant c with integral over the ball of c W(r/h) dV = 1, i.e. c = 1 / (h^3 * 4 pi int_0^1 W s^2 ds),
// 1/m^3. Only the kernel-density volume estimate needs it.
Real kernelNormalisation(Kernel kernel, Real h);

// One pair's term of the MLS gradient: (x_j - x_i) d_ij^T (Eq. 9 with the d_ij form of docs/DESIGN.md);
// deformationGradient (point_response.h) sums it over the displacements u_j - u_i.
Mat3 mlsGradientTerm(const Vec3& xi, const Vec3& xj, const Vec3& dij);

// Green-St Venant strain E = 1/2 (F^T F - I), Eq. 2 with the textbook 1/2.
Mat3 greenStrain(const Mat3& F);
// St Venant-Kirchhoff second Piola-Kirchhoff stress S = lambda tr(E) I + 2 mu E (tensor form,
// isotropic; Eq. 3 written with Lamé parameters), Pa.
Mat3 hookeStress(const Mat3& E, Real lambda, Real mu);
// Cofactor matrix of F, columns (c1 x c2, c2 x c0, c0 x c1) for the columns c0, c1, c2 of F;
// equals det(F) F^-T and d det(F) / dF (Eq. 12's derivative).
Mat3 cofactor(const Mat3& F);
// Force matrix G_i = -V_i F S - kv V_i (det F - 1) cof(F) (Eqs. 10-14): point i pushes neighbour j
// with G_i d_ij and itself with G_i d_i. volume in m^3, kv in Pa; result in N*m (times d: N).
Mat3 forceMatrix(const Mat3& F, const Mat3& S, Real volume, Real kv);
// Strain energy density mu E:E + lambda/2 tr(E)^2 + kv/2 (det F - 1)^2, J/m^3 (Eqs. 4, 11).
Real strainEnergyDensity(const Mat3& F, const Mat3& E, Real lambda, Real mu, Real kv);
// Von Mises equivalent of a symmetric stress tensor, sqrt(3/2 s:s) with s its deviator, Pa.
// The solver passes the second Piola-Kirchhoff stress S (equal to Cauchy at small strain).
Real vonMises(const Mat3& stress);
// How far F is from a rotation, as the substep rule reads it (sim::stretchStiffening):
// sqrt(1 + max_i |sigma_i^2 - 1|) over the singular values sigma_i of F (eigenvalues of F^T F,
// closed form): the largest principal stretch when F stretches most, sqrt(2 - sigma_min^2) when
// it compresses more than it stretches (StVK's stress, and so its geometric stiffness, grows under
// either); 1 for any rotation.
Real equivalentStretch(const Mat3& F);

// Everything one point's F gives (Eqs. 2-14), computed once: the only caller of greenStrain,
// hookeStress, forceMatrix and strainEnergyDensity outside the tests of those functions.
struct PointResponse {
  Mat3 F{1.0};            // deformation gradient (rest -> deformed)
  Mat3 stress{0.0};       // second Piola-Kirchhoff S, Pa (rest frame)
  Mat3 forceMatrix{0.0};  // G_i, N m (G_i d_ij is the force on neighbour j)
  Real energyDensity = 0.0;  // strain energy density incl. the kv term, J/m^3
  Real vonMises = 0.0;       // von Mises of S, Pa
  Real detF = 1.0;           // volume ratio (< 0: inverted neighbourhood)
  Real stretch = 1.0;        // equivalentStretch(F)
};
// F: the point's deformation gradient; volume V_i (m^3), Lamé lambda, mu and kv (Pa).
PointResponse pointResponse(const Mat3& F, Real volume, Real lambda, Real mu, Real kv);

}  // namespace mfem::sim::cpu
