#pragma once
// Each point's own share of the spectrum, for the substep rule (docs/DESIGN.md section 2, Substeps
// and stability). The stiffness of point i's energy V_i psi(F_i) couples the points of its
// neighbourhood {i} U N(i) through the MLS vectors d_ij; with its tangent modulus at most
// s_i M0 (s_i = sim::stretchStiffening of point i's own stretch, M0 = pWaveModulus), Gershgorin's
// theorem bounds the state's omega_max^2 by M0 times the largest row sum
//   g_p = (1 / m_p) sum_{i: p in {i} U N(i)} s_i V_i |d_ip| D_i,  D_i = |d_i| + sum_j |d_ij|,
// over the free points p. The rule scales the measured rest omega_max^2 by how much that largest
// row grew since rest (1 at rest, at most the largest s_i), instead of by the worst point's s_i:
// a point stretched where the body is soft raises only its own rows.
//   rowStiffening: max_p g_p(s) / max_p g_p(1), the frame's plan (a gather over the pairs);
//   guardStiffening: max_i r_i s_i, r_i = max_{p in {i} U N(i), free} g_p(1) / max_p g_p(1), an upper
//   bound of it from per-point values alone, which the GPU's STRAIN pass takes with one atomicMax
//   per point for the in-frame guard;
//   rowRiseStiffening: 1 + gamma max_p (g_p(s) - g_p(1)) / max_q g_q(1), gamma = M0 max_q g_q(1) /
//   omega_rest^2 (StepPolicy::rowRiseScale): Weyl's inequality, omega^2(K0 + dK) <= omega_rest^2 +
//   omega_max^2(dK), with Gershgorin's rows bounding the increase dK alone. Unlike rowStiffening's
//   ratio it bounds a rise local to rows below the largest (a thin limb's), where the ratio stays
//   near 1 (the in-frame guard takes it where the per-point bound would shorten the step).
#include "sim/core/precompute.h"

#include <cstdint>
#include <vector>

namespace mfem::sim::core {

class ThreadPool;

struct StiffnessRows {
  std::vector<Real> weight;  // #N: V_i D_i, m^2 (the point's energy's coupling, before |d_ip|)
  std::vector<Real> scale;   // #N: 1 / (m_p max_q g_q(1)) for a free point p, 0 for a fixed one
  std::vector<Real> guard;   // #N: r_i in [0, 1]
  std::vector<Real> rest;    // #N: g_p(1) / max_q g_q(1) for a free point p, 0 for a fixed one
  Real largest = 0.0;        // max_p g_p(1), m / kg (0 when no point is free)
};

// fixed: #N flags (core::fixedPoints). A body with no free point gets all scales and guards 0.
StiffnessRows stiffnessRows(const PointData& data, const std::vector<std::uint8_t>& fixed);
// s: #N per-point stiffening (>= 1). Both are >= 1 when some point is free (1 for s = 1 everywhere),
// and infinite when any s is not finite (a blown-up state: the rule then refuses to count).
double rowStiffening(const PointData& data, const StiffnessRows& rows, const std::vector<Real>& s,
                     ThreadPool* pool = nullptr);
double guardStiffening(const StiffnessRows& rows, const std::vector<Real>& s);
// gamma: StepPolicy::rowRiseScale (finite, > 0). Infinite when any s is not finite.
double rowRiseStiffening(const PointData& data, const StiffnessRows& rows, const std::vector<Real>& s, double gamma,
                         ThreadPool* pool = nullptr);

}  // namespace mfem::sim::core
