#pragma once
// The shell penalty: the stabilisation where a body is one tet thick (docs/DESIGN.md section 2,
// Thin bodies). The tet term pins the MLS gradient to the render tets' linear fields; where a tet
// spans the body from surface to surface (every corner on the boundary), its linear field cannot
// follow bending across the thickness, and the tet term locks thin parts (-20 % to -37 % on the
// thin native meshes, DESIGN section 2). So those shell tets carry no tet term (PointData::tetVolume
// 0), and each shell point (a point all of whose tets are shell tets) carries instead a penalty on
// what a quadratic fit over its stencil cannot follow, which bending does not feel and the
// zero-energy modes of nodal integration do. A corner of a shell tet that is no shell point keeps
// the tet term on its other tets.
//
// For shell point r at point i, with stencil entries e = (q, y_e = (X_q - X_i) / h_i) for i and its
// neighbours with |y_e| < kShellStencilRadius, weights
// W_e = s_r w(|y_e|) (w(t) = (1 - t^2)^3, s_r = V_i / (h_i^2 sum_e w)), the quadratic basis
// B(y) = (1, y, y_x^2, y_y^2, y_z^2, y_x y_y, y_y y_z, y_z y_x) and A_r = sum_e W_e B_e B_e^T + R_r
// (R_r the ridge on the six quadratic coefficients, kShellRidge of A's mean diagonal):
//   c_r = A_r^-1 sum_e W_e B_e (u_q - u_i)^T   (10 x 3, the fit of u relative to u_i)
//   E_r = 1/2 k sum_e W_e |u_q - u_i - B_e^T c_r|^2,   k = stabilizationModulus (2 c mu s).
// Zero for every linear field (the ridge spares the constant and linear coefficients), invariant
// under a rotation of the deformed state (the fit commutes with it), so momentum and angular
// momentum are kept; a quadratic form of u, with the exact force
//   f_q = -k sum_{entries e of q} W_e (u_q - B_e^T P_r),   P_r = c_r + A_r^-1 R_r c_r + u_i e_0
// (e_0 the constant coefficient; dE/du through c's dependence on u gives the A^-1 R c term), and
// c_r + A_r^-1 R_r c_r = M_r b_r with M_r = A_r^-1 + A_r^-1 R_r A_r^-1 precomputed, b_r the fit's
// right-hand side: one 10 x 10 product per shell point. A
// substep evaluates it in two sweeps: per shell point r, each of its entries' prediction
// z_e = B_e^T P_r (shellPredictions); per point q, f_q = -k sum_{entries e of q} W_e (u_q - z_e)
// (shellForce), so the gather reads one vector per entry. shaders/common/shell_penalty.glsl and
// shaders/sim/shell_fit.comp are the GLSL twins.
#include "sim/core/precompute.h"

#include <array>
#include <cstdint>
#include <vector>

namespace mfem::sim::core {

class ThreadPool;

inline constexpr int kShellBasis = 10;   // quadratic monomials in 3-D
inline constexpr Real kShellRidge = 1e-3;  // of the mean diagonal of sum_e W_e B_e B_e^T
// The stencil: the neighbours within this fraction of h_i (weight w > 8 % of the centre's), about
// 40 % of the MLS neighbourhood. Measured against the whole support (2026-12-24, docs/DESIGN.md
// section 2, Thin bodies): the organ errors within 1.2 points, the beams unchanged, and the fit's
// cost per shell point about halved.
inline constexpr Real kShellStencilRadius = 0.75;

using ShellCoefficients = std::array<Vec3, kShellBasis>;  // row m = the coefficient of basis function m

std::array<Real, kShellBasis> shellBasis(const Vec3& y);

// Marks the shell tets of d's tets (d.tetVolume = 0; `boundary`: #N flags of mesh::boundaryVertices)
// and fills d's shell arrays. After tetShapeData, before the tet pairs are built. A stencil whose
// fit is singular in its linear part (fewer than four points off a plane) gets a pseudo-inverse.
void buildShellPenalty(PointData& d, const std::vector<std::uint8_t>& boundary);

// c_r (the fit of u - u_i) and P_r (what the forces need) of shell point r; u = x - X, #N.
ShellCoefficients shellFit(const PointData& d, const std::vector<Vec3>& u, std::uint32_t r);
ShellCoefficients shellForceCoefficients(const PointData& d, const std::vector<Vec3>& u, std::uint32_t r);
// E_r, J.
Real shellEnergy(const PointData& d, const std::vector<Vec3>& u, std::uint32_t r, Real k);
// z_e = B_e^T P_r of every stencil entry into z (resized to #entries), m. pool: optional.
void shellPredictions(const PointData& d, const std::vector<Vec3>& u, std::vector<Vec3>& z, ThreadPool* pool);
// The same for shell points [begin, end) only, from the positions x (#N; u = x - X taken as it is
// read), into z (already #entries): what a sweep over the points can run beside its own work before
// every u is written (the CPU solver's strain pass).
void shellPredictionsAt(const PointData& d, const std::vector<Vec3>& x, std::size_t begin, std::size_t end,
                        std::vector<Vec3>& z);
// f_q from the entries' predictions z (shellPredictions), N.
Vec3 shellForce(const PointData& d, const std::vector<Vec3>& u, const std::vector<Vec3>& z, std::uint32_t q, Real k);

}  // namespace mfem::sim::core
