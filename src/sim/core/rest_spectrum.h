#pragma once
// The highest frequency of the linearised meshless system at rest, for the spectral substep rule
// (sim::stableDt, settings.h; docs/DESIGN.md section 2). omega_max^2 = lambda_max(M^-1 K) with K
// the stiffness -df/dx at the rest positions of the free body (no fixed points: a constraint can
// only lower the largest eigenvalue, so the estimate holds for every fixed set, floor and sphere).
// Both solvers use it (the GPU solver on its CPU copy of the precompute), so the rule is the same.
#include "sim/core/precision.h"
#include "sim/core/precompute.h"
#include "sim/core/settings.h"
#include "sim/core/step_policy.h"

#include <optional>

namespace mfem::sim::core {

class ThreadPool;

inline constexpr int kLanczosSteps = 60;  // Krylov dimension; see estimateRestSpectrum

struct SpectrumEstimate {
  double omegaSquared = 0.0;  // largest Ritz value + its residual bound, 1/s^2 (an upper estimate)
  double ritz = 0.0;          // the largest Ritz value alone, 1/s^2 (a lower bound of lambda_max)
  int steps = 0;              // Lanczos steps taken
};

// Lanczos on the symmetric M^-1/2 K M^-1/2 (no reorthogonalisation: lost orthogonality only repeats
// Ritz values, and every Ritz value lies inside the spectrum), from a fixed pseudo-random start, for
// min(steps, 3N) steps. K v is the central difference (f(X - e v) - f(X + e v)) / 2e of the internal
// forces (core::internalForces, so every material and kernel the solver has is covered), with e such
// that max |e v| = 1e-6 mean edges: the linear part exactly, the cubic remainder ~1e-12 relative.
// The result adds the top Ritz pair's residual |beta_k s_k|, which bounds the distance from the
// Ritz value to an eigenvalue of K. pool: optional (null: serial).
SpectrumEstimate estimateRestSpectrum(const PointData& data, const Material& material, int steps = kLanczosSteps,
                                      ThreadPool* pool = nullptr);
// The same estimate linearised about the state `at` (#N positions, world m) instead of the rest
// positions: the free body's omega_max^2 there, material and geometric stiffness both (K = -df/dx at
// `at`). Not used by the substep rule (a state changes every frame, and the rule's R is a bound that
// needs no Krylov run); `meshless-bench substeps` takes it to show how far the state's own spectrum
// moves against R. Throws std::invalid_argument when at.size() != #N.
SpectrumEstimate estimateSpectrum(const PointData& data, const Material& material, const std::vector<Vec3>& at,
                                  int steps = kLanczosSteps, ThreadPool* pool = nullptr);

// Caches estimateRestSpectrum for one precompute. A new precompute (invalidate()), a Poisson ratio or
// a kv / E ratio the cache was not made for re-estimates; E and density scale it exactly
// (K is proportional to E at fixed nu and kv / E, M to density).
class RestSpectrum {
 public:
  void invalidate() { cached_.reset(); }
  // omega_max^2 (1/s^2) at rest for `material`, estimating when needed.
  double omegaSquared(const PointData& data, const Material& material, ThreadPool* pool = nullptr);
  // What sim::stableDt needs of this discretisation under `settings`: a = data.minSpacing and, under
  // the spectral rule only, omegaSquared (the geometric rule never estimates). Both solvers' own.
  StabilityScale scale(const PointData& data, const Settings& settings, ThreadPool* pool = nullptr);

 private:
  struct Cached {
    Material material;
    SpectrumEstimate estimate;
  };
  std::optional<Cached> cached_;
};

}  // namespace mfem::sim::core
