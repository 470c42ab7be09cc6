#pragma once
// The nodal integration's divergence consistency (docs/DESIGN.md section 2, Integration
// correction). The internal force on point p is f_p = -sum_i V_i P_i d_ip over the points i whose
// stencil {i} U N(i) holds p (d_ii = d_i). Under a uniform stress P the exact weak form gives
// f_p = -P b_p with b_p = the integral of p's shape function times the outward normal over the
// body's surface: 0 inside, the lumped area vector (sum over p's surface faces of A n / 3) on it.
// Nodal integration with the MLS vectors alone gives sum_i V_i d_ip != b_p wherever the point set
// is irregular or one-sided, so a uniformly stressed body feels spurious forces, and the error
// does not vanish as the points grow (the integration constraint of Chen et al. 2001).
//
// correctIntegration adds to every d_ip (p in {i} U N(i)) the smallest correction delta_ip (in the
// norm sum delta_ip^2 / omega_ip, omega_ip = W(|X_ip|, h_i) / W(0, h_i)) that keeps each stencil
// exact for linear fields (sum_p delta_ip = 0 and sum_p delta_ip (X_p - X_i)^T = 0, so F stays
// exact for every affine motion and the rest state gives F = I) and makes
//   sum_i V_i d_ip = b_p  for every p.
// The correction is delta_ip = omega_ip V_i (mu_p - fit_i(mu)(X_p)), fit_i the omega-weighted
// linear fit over i's stencil, with mu (one vector per point) the solution of a symmetric
// positive semi-definite system solved by conjugate gradients. Forces stay -dE/dx (the energy's
// gradient operator is the corrected d), momentum and torque are conserved.
#include "mesh/tet_mesh.h"
#include "sim/core/precompute.h"

#include <cstddef>

namespace mfem::sim::core {

// b_p for every point (m^2): the boundary faces' area vectors A n / 3 at their corners.
std::vector<Vec3> boundaryAreaVectors(const mesh::TetMesh& mesh);
// sum_i V_i d_ip for every point p (m^2), from the forward lists.
std::vector<Vec3> integratedGradients(const PointData& data);

// Corrects data.dij and data.di in place (needs volumes and the forward lists; the reverse lists
// must be rebuilt afterwards). mesh: the tets the volumes came from (their boundary gives b_p).
IntegrationCorrection correctIntegration(PointData& data, const mesh::TetMesh& mesh, Kernel kernel);

}  // namespace mfem::sim::core
