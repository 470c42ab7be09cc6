#pragma once
// One sample point's response to a deformed state: the deformation gradient from its neighbour
// lists, then elasticity.h's pointResponse (stress, force matrix, energy density, von Mises, det F,
// stretch). Every C++ site that needs any of these per point calls the two functions here;
// shaders/common/point_response.glsl is the GLSL twin (docs/DESIGN.md section 2).
#include "sim/core/elasticity.h"
#include "sim/core/precompute.h"
#include "sim/core/settings.h"

#include <cstdint>
#include <vector>

namespace mfem::sim::core {

class ThreadPool;

// F_i = I + sum_{j in N(i)} (u_j - u_i) d_ij^T, u = x - X, over data's forward list: the MLS
// displacement gradient of Müller et al. 2004 (Eqs. 8-9 in the d_ij form), F = I + grad u. Equal to
// sum_j (x_j - x_i) d_ij^T wherever sum_j x_ij d_ij^T = I (every well-conditioned point), but the rest
// state gives F = I exactly, and a small strain of a stiff body keeps its float32 digits on the GPU
// (x_j - x_i of nearby points cancels; u_j - u_i does not carry X). x: #N deformed positions
// (world, m); i < #N.
Mat3 deformationGradient(const PointData& data, const std::vector<Vec3>& x, std::uint32_t i);

// pointResponse(deformationGradient(data, x, i), V_i, the model, Lamé parameters and kv of `material`).
PointResponse pointResponse(const PointData& data, const std::vector<Vec3>& x, std::uint32_t i,
                            const Material& material);

// f_p = G_p d_p + sum_{(k, d_kp) in R(p)} G_k d_kp: the gather form both solvers' force passes use.
// G: #N force matrices (N m); result in N.
Vec3 gatherForce(const PointData& data, const std::vector<Mat3>& G, std::uint32_t p);

// The tet stabilisation (docs/DESIGN.md section 2, Zero-energy modes). Per render tet t, F_t =
// I + sum_a u_a g_a^T is the tet's own gradient (exact for its linear field) and Fbar_t the mean of
// the MLS F of its four corners; the energy is 1/2 k sum_t V_t |F_t - Fbar_t|^2 with k =
// stabilizationModulus(material) = 2 c mu, the shear modulus only: lambda in k (as in
// c (4 mu + lambda) / 3, the elasticity tensor's mean, 17.7 c mu at nu = 0.49) imports the volumetric
// locking of linear tets and stiffens nearly incompressible bodies (docs/DESIGN.md section 2, Tet
// stabilisation). Both gradients are exact for every linear displacement
// field, so the rest state, rigid motions and the patch test feel nothing; the energy depends on
// differences of u only and |Q D| = |D| for a rotation Q, so linear and angular momentum are kept.
// Its force is -dE/dx in the gather form: Fbar_t depends on F_v, which adds k/4 sum_{t at v} V_t D_t
// to v's force matrix G_v (gatherForce then spreads it like the elastic stress), and F_t on the
// corners directly, which gives p the tet force -k sum_{t at p} V_t D_t g_{t,p}.
// Times data.stabilizationScale: k = 2 c mu s.
double stabilizationModulus(const Material& material, const PointData& data);
// The scale for points of mean tet edge `simulated` that stand for a loaded mesh of mean edge
// `loaded` (the simulation-resolution knob, docs/DESIGN.md section 6): min(1, loaded / simulated).
// The tet term's stiffening of a smooth field grows with the tet size, so at a fixed c coarser
// points lock more than the mesh c was chosen on; keeping k times the spacing makes a coarsened
// run stiffen as the loaded mesh does. A finer simulation keeps c (it converges as it is refined).
// Throws std::invalid_argument unless both are > 0 and finite.
double coarsenedStabilizationScale(double loaded, double simulated);
// `scale` when it is in (0, 1] (what the solvers accept as PointData::stabilizationScale), else
// std::invalid_argument naming `who`.
double checkedStabilizationScale(double scale, const char* who);
// The tet term's functions take the state as displacements u = x - X (#N, m) with the MLS gradients
// F (#N) at it: they read u, never x, so a solver that keeps the u of its strain pass beside F reads
// one array per point fewer.
std::vector<Vec3> displacements(const PointData& data, const std::vector<Vec3>& x);
// V_t (F_t - Fbar_t) of tet t.
Mat3 tetDifference(const PointData& data, const std::vector<Vec3>& u, const std::vector<Mat3>& F, std::uint32_t t);
struct StabilizationResponse {
  Mat3 forceMatrix{0.0};  // k/4 sum_{t at p} V_t D_t, N m (adds to G_p)
  Vec3 tetForce{0.0};     // -k sum_{t at p} V_t D_t g_{t,p}, N
  Real energy = 0.0;      // p's quarter of its tets' 1/2 k V_t |D_t|^2, J
};
// VD: #T values of tetDifference; k in Pa.
StabilizationResponse stabilizationResponse(const PointData& data, const std::vector<Mat3>& VD, std::uint32_t p,
                                            Real k);
// The stabilisation energy of a whole state in the tet form, the one place the two functions above
// are run over the mesh (the energy has no pair form): for every point p, energyDensity[p] += its
// share of the energy / V_p (J/m^3), and each shell point's shell penalty (shell_penalty.h) its own.
// k = stabilizationModulus(material). pool: optional (null: serial).
void addStabilizationEnergy(const PointData& data, const std::vector<Vec3>& u, const std::vector<Mat3>& F, Real k,
                            std::vector<double>& energyDensity, ThreadPool* pool);

// The same forces in pair form, what the substeps run (one sweep over each point's tet pairs,
// PointData::tetPairs, instead of one over the tets and one over the points): G[p] += k/4 sum_{t at p}
// V_t D_t and tetForce[p] = -k sum_{t at p} V_t D_t g_{t,p}, equal to stabilizationResponse's up to
// rounding, without the energy. addStabilizationForces also adds the shell penalty's force
// (shell_penalty.h: each shell point's fit and its entries' predictions, then their gather in the
// same sweep as the tet pairs) to tetForce[p], so
// tetForce is the whole stabilisation's force beside G. pool: optional (null: serial).
StabilizationResponse stabilizationForces(const PointData& data, const std::vector<Vec3>& u, const std::vector<Mat3>& F,
                                          std::uint32_t p, Real k);
// shellPrediction: the shell penalty's per-entry predictions, scratch the caller keeps between
// substeps (resized here; a solver's member, so a substep allocates nothing).
void addStabilizationForces(const PointData& data, const std::vector<Vec3>& u, const std::vector<Mat3>& F, Real k,
                            std::vector<Mat3>& G, std::vector<Vec3>& tetForce, std::vector<Vec3>& shellPrediction,
                            ThreadPool* pool);
// addStabilizationForces with the shell predictions already made (shellPrediction: #entries, from
// shellPredictionsAt in the caller's own sweep over the points; the CPU solver's strain pass).
void addPredictedStabilizationForces(const PointData& data, const std::vector<Vec3>& u, const std::vector<Mat3>& F,
                                     Real k, std::vector<Mat3>& G, std::vector<Vec3>& tetForce,
                                     const std::vector<Vec3>& shellPrediction, ThreadPool* pool);

// Internal elastic forces at positions x (#N, world m): f = -dE/dx of sum_i V_i psi(F_i) plus the
// tet stabilisation when material.stabilization > 0, N, #N.
// pool: optional, parallel over points (null: serial).
std::vector<Vec3> internalForces(const PointData& data, const std::vector<Vec3>& x, const Material& material,
                                 ThreadPool* pool = nullptr);

}  // namespace mfem::sim::core
