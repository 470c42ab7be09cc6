#pragma once
// initPointData: the rest-state data of Müller et al. 2004 section 4, computed once per mesh,
// kernel and support: neighbours, lumped masses and volumes, moment-matrix inverses (Eq. 7), the
// per-pair vectors d_ij = A_i^-1 x_ij w_ij and d_i = -sum_j d_ij, and the reverse (gather) lists.
// Struct of arrays; every array is indexed by point (#N = mesh vertices) or by pair (CSR).
#include "mesh/tet_mesh.h"
#include "sim/core/precision.h"
#include "sim/core/settings.h"

#include <array>
#include <cstddef>
#include <cstdint>
#include <vector>

namespace mfem::sim::core {

// How the per-point volumes V_i are obtained.
enum class VolumeSource {
  LumpedTets,     // V_i = sum_{tets t containing i} vol_t / 4; m_i = rho V_i (exact totals)
  KernelDensity,  // the paper's estimate for point sets: rho_i = sum_j m_j W_ij, V_i = m_i / rho_i
};

// What the integration correction (integration_correction.h) did to the MLS vectors.
struct IntegrationCorrection {
  double residualBefore = 0.0;  // max_p |sum_i V_i d_ip - b_p| / max_p |b_p|, before
  double residualAfter = 0.0;   // the same after the correction
  double largestChange = 0.0;   // max |delta_ip| / max |d_ip|
  int iterations = 0;           // conjugate-gradient iterations
};

struct PointData {
  // Per point (#N).
  std::vector<Vec3> restPosition;  // X_i, m (rest frame)
  std::vector<Real> mass;          // m_i, kg
  std::vector<Real> volume;        // V_i, m^3
  std::vector<Real> support;       // h_i, m (grown above the base radius where conditioning needed it)
  std::vector<Mat3> momentInverse; // A_i^-1, m^-2 (A_i = sum_j x_ij x_ij^T w_ij, Eq. 7)
  std::vector<Vec3> di;            // d_i = -sum_j d_ij, 1/m

  // Forward CSR: the neighbours j of point i are neighbours[neighbourOffset[i] .. neighbourOffset[i+1]),
  // each with its vector dij (1/m). i itself is not in its list. Sorted by j within a point.
  std::vector<std::uint32_t> neighbourOffset;  // #N + 1
  std::vector<std::uint32_t> neighbours;       // #pairs
  std::vector<Vec3> dij;                       // #pairs

  // Reverse CSR for the gather form: for point p, reverseNeighbours[reverseOffset[p] .. [p+1]) are
  // all k with p in N(k), with dkp = k's vector d_kp (NOT d_pk). Sorted by k within a point.
  std::vector<std::uint32_t> reverseOffset;      // #N + 1
  std::vector<std::uint32_t> reverseNeighbours;  // #pairs
  std::vector<Vec3> dkp;                         // #pairs

  // The render tets for the tet stabilisation (point_response.h, tetDifferences; docs/DESIGN.md
  // section 2, Zero-energy modes), #T each: corners, rest volume V_t (m^3, 0 for a degenerate tet)
  // and the rest gradients g_a of the linear shape functions (1/m, sum_a g_a = 0, all 0 when
  // degenerate), so that F_t = I + sum_a u_a g_a^T.
  std::vector<glm::uvec4> tets;
  std::vector<Real> tetVolume;  // 0 also for a shell tet (below), which the tet term leaves out
  std::vector<std::array<Vec3, 4>> tetGradient;
  // Point -> tet CSR: pointTets[pointTetOffset[p] .. [p+1]) = 4 t + a for every corner a of a tet t
  // that is p, sorted.
  std::vector<std::uint32_t> pointTetOffset;  // #N + 1
  std::vector<std::uint32_t> pointTets;       // 4 #T
  // The same tets in pair form, what the substeps use (point_response.h, stabilizationForces): for
  // point p the points q sharing a non-degenerate tet with it (p itself included, sorted) in
  // tetPairs[tetPairOffset[p] .. [p+1]), each with, summed over the tets t at both p and q,
  //   tetPairA = (a_pq, w_pq) = (sum V_t g_{t,q} (m^2), sum V_t (m^3)),
  //   tetPairC = (c_pq, b_pq) = (1/4 sum V_t g_{t,p} (m^2), sum V_t g_{t,q} . g_{t,p} (m)),
  // so that sum_{t at p} V_t D_t = sum_q (u_q - u_p) a_pq^T - w_pq / 4 (F_q - I) and
  // sum_{t at p} V_t D_t g_{t,p} = sum_q b_pq (u_q - u_p) - (F_q - I) c_pq (sum_q a_pq = 0 and
  // sum_q b_pq = 0 because sum_a g_{t,a} = 0).
  std::vector<std::uint32_t> tetPairOffset;  // #N + 1
  std::vector<std::uint32_t> tetPairs;       // #tet pairs
  std::vector<glm::dvec4> tetPairA, tetPairC;  // #tet pairs each
  // Shell tets, those with every corner on the body's boundary (one tet across the thickness),
  // carry no tet term: tetVolume is 0 for them as for a degenerate tet, and the tet pairs leave
  // them out. The points all of whose tets are shell tets carry the shell penalty instead
  // (shell_penalty.h; docs/DESIGN.md section 2, Thin bodies): per shell point r = 0 .. #S - 1, a
  // ridge-regularised quadratic fit over its stencil {i} U N(i) and a penalty on what the fit
  // cannot follow.
  std::vector<std::uint32_t> shellPoints;   // #S: the point i of shell point r, ascending
  std::vector<std::uint32_t> shellOffset;   // #S + 1: r's stencil is entries [shellOffset[r], [r+1])
  std::vector<std::uint32_t> shellStencil;  // #entries: q (i itself first, then N(i) within 0.75 h_i in its order)
  std::vector<glm::dvec4> shellBasis;       // #entries: (y = (X_q - X_i) / h_i, weight s_i w(|y|))
  std::vector<std::array<Real, 100>> shellInverse;  // #S: A_r^-1 = (sum_e weight_e B_e B_e^T + R_r)^-1, row-major,
                                                    // R_r = rho_r diag(0, 0, 0, 0, 1, 1, 1, 1, 1, 1)
  std::vector<std::array<Real, 100>> shellForceMatrix;  // #S: A_r^-1 + A_r^-1 R_r A_r^-1, row-major (the forces' fit)
  // Gather lists: for point q, shellGather[shellGatherOffset[q] .. [q+1]) = (entry e, shell point r)
  // for every stencil entry e (of r) that is q, sorted by e.
  std::vector<std::uint32_t> shellGatherOffset;  // #N + 1
  std::vector<glm::uvec2> shellGather;           // #entries
  std::size_t shellTets = 0;                     // tets left to the shell penalty

  // The tet stabilisation's strength relative to material.stabilization (stabilizationModulus): 1,
  // or below 1 for points coarser than the mesh the user loaded (coarsenedStabilizationScale).
  Real stabilizationScale = 1.0;

  // Diagnostics.
  Real meanEdge = 0.0;           // mean tet edge length, m (the spacing `support` multiplies)
  Real baseSupport = 0.0;        // support factor * meanEdge, m
  Real minSpacing = 0.0;         // smallest |X_j - X_i| over all neighbour pairs, m (CFL length a)
  Real restDiagonal = 0.0;       // rest bounding-box diagonal, m (sim::runawaySpeedLimit's D)
  std::size_t grownSupport = 0;  // points whose h_i had to grow for conditioning
  std::size_t isolated = 0;      // points still ill-conditioned after growing (A_i pseudo-inverted)
  IntegrationCorrection integration;  // integration_correction.h; all 0 when it did not run

  std::size_t size() const { return restPosition.size(); }
};

// Smallest / largest eigenvalue ratio below which a moment matrix counts as ill-conditioned;
// h_i is then grown by kSupportGrowth up to kMaxSupportGrowth times the base radius.
inline constexpr Real kMinMomentConditioning = 1e-3;
inline constexpr Real kSupportGrowth = 1.25;
inline constexpr Real kMaxSupportGrowth = 4.0;

// Builds the rest data. Neighbours are found with a uniform grid of cell size h (O(N) for
// bounded density). mesh.tets is needed for the mean edge length and lumped volumes; with
// VolumeSource::KernelDensity the tets only give the spacing. density in kg/m^3 (> 0).
// Throws std::invalid_argument on an empty mesh, a tet index out of range, supportFactor <= 0 or
// density <= 0. A point that stays ill-conditioned after growing h gets a pseudo-inverse
// (eigenvalues below the threshold dropped) and is counted in `isolated`, never a NaN.
// Integration::Consistent corrects the MLS vectors (integration_correction.h; lumped volumes only:
// with VolumeSource::KernelDensity the volumes do not sum to the body's and no correction can
// integrate exactly, so it throws std::invalid_argument).
PointData initPointData(const mesh::TetMesh& mesh, Kernel kernel, double supportFactor,
                        double density = 1000.0, Integration integration = Integration::Nodal,
                        VolumeSource volumes = VolumeSource::LumpedTets);

// Mean length of the 6 edges of every tet (edges shared by tets counted once per tet), m.
double meanTetEdge(const mesh::TetMesh& mesh);

// Fixed-point flags (#N, 1 = fixed): points whose rest position lies inside any of settings.fixed
// (boxes in rest coordinates, bounds inclusive) or is listed in settings.fixedIndices. Shared by the
// CPU and GPU solvers. Throws std::invalid_argument for a fixed index >= #N.
std::vector<std::uint8_t> fixedPoints(const PointData& data, const Settings& settings);

}  // namespace mfem::sim::core
