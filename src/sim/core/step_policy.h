#pragma once
// The step policy both runners call (sim/cpu, sim/gpu): the stable substep of a state, the frame's
// plan and the in-frame guard (docs/DESIGN.md section 2). Plain functions of Settings, no GL.
#include "sim/core/settings.h"

#include <algorithm>

namespace mfem::sim {

// How much stiffer than at rest the material can be when no principal stretch exceeds s (and, by
// equivalentStretch's definition, none is below sqrt(max(0, 2 - s^2))): a bound on the largest tangent
// modulus of dP/dF relative to the rest P-wave modulus M0 = lambda + 2 mu + kv, per material.model,
//   (M_el T(s) / T(1) + kv max(1, 2 s^4 - s)) / M0,  M_el = lambda + 2 mu, e = s^2 - 1,
// T(s) / T(1) the model's own bound (MaterialModelInfo::elasticStiffening, core/material_model.cpp).
// The volume term's d[(J - 1) cof F] is at most |cof F|^2 + |J - 1| |d cof F| <= s^4 + s (s^3 - 1).
// 1 for s <= 1. The bound assumes det F > 0: an inverted point of a model with a J term is stiffer
// than s says (the J term pushes back; StVK's energy is blind to the sign). Measured stable steps per
// model: MaterialModels.MeasureLargestStableDt (tests/sim/material_model_test.cpp).
double stretchStiffening(const Material& material, double maxStretch);

// What the substep rule needs to know of a discretisation.
struct StabilityScale {
  double minSpacing = 0.0;        // a: smallest neighbour spacing of the precompute, m (geometric rule)
  double restOmegaSquared = 0.0;  // omega_max^2 of M^-1 K at rest for the settings' material, 1/s^2
                                  // (core::RestSpectrum; spectral rule)
};

// The substep rule both solvers use (docs/DESIGN.md section 2) at a state's stiffening s >= 1, how
// much the state's omega_max^2 grew since rest: the solvers measure it per point
// (core/stiffness_rows.h: each point's stretchStiffening applied to its own rows of the spectrum;
// the CPU solver every strain pass, the GPU solver in its watchdog pass and STRAIN, see
// gpu_solver.h). The maxStretch forms take s = stretchStiffening(material, maxStretch), the bound of
// a body stretched by maxStretch everywhere.
//   spectral:  omega^2 = restOmegaSquared s + (settings.drag ? dragStiffness : 0), and with damping
//              c the leap-frog step with a = f/m - c v is stable for dt^2 omega^2 < 4 - 2 c dt, so
//              stableDt = spectralSafety (sqrt(c^2 + 4 omega^2) - c) / omega^2 (2 / omega at c = 0);
//   geometric: stableDt = C a / (c_p sqrt(s)) (C = settings.cflSafety, c_p = pWaveSpeed);
//   substepsPerFrame = settings.substeps when > 0, else max(1, ceil(dt / stableDt)).
// Throws std::runtime_error ("the state is not finite ...") when maxStretch or s is not finite: a
// blown-up state has no meaningful stable step, and counting one from it would give 2^30 substeps.
double stableDt(const Settings& settings, const StabilityScale& scale, double maxStretch = 1.0);
int substepsPerFrame(const Settings& settings, const StabilityScale& scale, double maxStretch = 1.0);
double stableDtAt(const Settings& settings, const StabilityScale& scale, double stiffening);
int substepsPerFrameAt(const Settings& settings, const StabilityScale& scale, double stiffening);
// The in-frame guard both solvers apply after each substep's measurement (the CPU re-splits the rest
// of the frame, the GPU's substep clock caps the step), at the guard's stiffening
// (core::guardStiffening, an upper bound of the plan's that needs no gather): the stability limit
// itself, i.e. stableDtAt with spectralSafety = kInFrameSpectralSafety (1) under the spectral rule,
// stableDtAt under the geometric one. The plan keeps spectralSafety's margin for the stretch a frame-old measurement
// misses; guarding at the margin instead would re-plan every sagging frame (and leave the GPU run,
// which cannot re-plan, simulating less than real time).
inline constexpr double kInFrameSpectralSafety = 1.0;
// A frame whose guard shortened its step (the CPU's re-split, the GPU's substep clock) holds that
// frame's mean step: the next frame counts at least what a whole frame at it needs, and each frame
// that shortens nothing lets that count relax by kHeldDecay towards the plan's. A step that sprang
// back to the plan's at every frame start followed the state through each fast oscillation and
// pumped energy into it (REPORT section 4's blocks; docs/DESIGN.md section 2). Measured on those
// blocks, both backends, |det F - 1| after 5 s: relaxing by 0.5 a frame left the folded corotated
// one at 0.13 (CPU), 0.9 the squeezed neo-Hookean one at 0.067 (GPU path, it recovered at 4.9 s),
// 0.95 and 0.97 brought every one to 0.034 or below, as a count held for 30 frames did. 0.95 costs
// the liver's scripted drag about 1 % more substeps than no hold, where the 30-frame hold cost 13 %.
inline constexpr double kHeldDecay = 0.95;
double inFrameStableDt(const Settings& settings, const StabilityScale& scale, double stiffening);
// The stiffening above which inFrameStableDt is shorter than dt (the inverse of it; infinite where
// nothing oscillates): the GPU's STRAIN asks for the rows' gather only above it.
double inFrameStiffeningLimit(const Settings& settings, const StabilityScale& scale, double dt);
// gamma of core::rowRiseStiffening: M0 max_p g_p(1) / omega_rest^2 (M0 = pWaveModulus, largestRow =
// StiffnessRows::largest), how far Gershgorin's rows overestimate the rest spectrum (the liver scene
// 2.5, the raptor 43). Infinite under the geometric rule or where nothing oscillates: the guard
// then keeps its per-point bound.
double rowRiseScale(const Settings& settings, const StabilityScale& scale, double largestRow);
// The stretch the in-frame guard's rows' rise (core::rowRiseStiffening) takes for a point whose
// last two strain passes measured `previous` and then `stretch`: the stretch one more substep at
// that rate would reach, stretch + max(0, stretch - previous), so that the rows bound the stiffness
// over the substep they let run, not only at its start (under a hard pull on a soft body,
// Drag.HardPullOnASoftBodyRePlansWithinTheFrame, rows at the substep's start let the stretch outrun
// them: 12 substeps, 33 m/s, non-finite in the next frame; docs/DESIGN.md section 2). The GPU's
// STRAIN has the float twin (substep_clock.glsl, clockGuardStretch).
inline double guardStretch(double stretch, double previous) { return stretch + std::max(0.0, stretch - previous); }

// The in-frame guard's inputs for one frame, in the units stableDt uses: the GPU's substep clock
// (sim/gpu/substep_clock.h) uploads exactly these, so its float twin of inFrameStableDt evaluates
// the same rule as the CPU runner's re-split (STRAIN measures the stiffening).
struct InFrameGuard {
  bool geometric = false;         // SubstepRule::Geometric, else Spectral
  double restOmegaSquared = 0.0;  // 1/s^2
  double dragOmegaSquared = 0.0;  // settings.drag ? dragStiffness : 0, 1/s^2
  double damping = 0.0;           // 1/s
  double spectralSafety = kInFrameSpectralSafety;
  double cflSafety = 0.0;
  double minSpacing = 0.0;        // m
  double pWaveSpeed = 0.0;        // m/s at rest
};
// The per-point stiffening's inputs (stretchStiffening's material scalars), which STRAIN and the
// GPU watchdog evaluate in float.
struct StiffeningMaterial {
  double lambda = 0.0, mu = 0.0, kv = 0.0;  // Pa
  int modelId = 0;                           // glslId(material.model)
};
StiffeningMaterial stiffeningMaterial(const Material& material);
InFrameGuard inFrameGuard(const Settings& settings, const StabilityScale& scale);
// The CPU runner's re-split after a guard: the rest of the frame, `left` s, in equal substeps no
// longer than min(dt, stable). The GPU cannot add draws without a readback, so its clock instead
// caps each planned substep at the stable step (the frame then runs in slow motion).
double resplitDt(double dt, double left, double stable);

// One frame's substeps under an optional cap (the viewer's interactivity limit, app::ViewerState).
struct SubstepPlan {
  int count = 1;       // substeps to run this frame (>= 1)
  double dt = 0.0;     // s per substep: frame dt / required, so never longer than the stable one
  int required = 1;    // substeps a real-time frame needs (substepsPerFrame)
  int cap = 0;         // the frame's substep cap (<= 0: none); the CPU solver's in-frame re-plan keeps to it too
  double simulatedFraction() const { return double(count) / double(required); }  // of real time, (0, 1]
};
// required = the rule's count for the frame (>= 1). maxSubsteps <= 0 means no cap: count = required.
// Above a cap, count = maxSubsteps with the same substep dt = settings.dt / required: the frame
// simulates count * dt < settings.dt (slow motion) and stays as stable as the uncapped frame.
SubstepPlan planSubsteps(const Settings& settings, int required, int maxSubsteps);

// The count a frame whose guard shortened its step holds, relaxing by kHeldDecay a frame (both
// runners own one: the CPU renews it after a re-split, the GPU after a clean check of a frame its
// clock shortened; StepPolicy's counts take it into account under the automatic rule).
class HeldSubsteps {
 public:
  void hold(double count);  // the next frame counts at least ceil(count) (capped like a plan)
  void endFrame();          // a frame that renewed nothing: the count relaxes by kHeldDecay (to 0)
  void clear() { count_ = 0; }
  int count() const { return count_; }  // 0 when nothing is held

 private:
  int count_ = 0;
};

// The policy of one solver's settings and discretisation, the object both runners ask for the plan
// and the in-frame guard (the free functions above are its parts). Cheap to make: solvers build one
// per call from their settings and their stability scale.
class StepPolicy {
 public:
  StepPolicy(const Settings& settings, const StabilityScale& scale) : settings_(settings), scale_(scale) {}
  // Whether the rule is automatic (settings.substeps == 0): only then is a frame guarded in flight.
  bool automatic() const { return settings_.substeps == 0; }
  // At the state's stiffening (the plan's: core::rowStiffening).
  double stableDt(double stiffening) const { return sim::stableDtAt(settings_, scale_, stiffening); }
  int substepsPerFrame(double stiffening) const { return sim::substepsPerFrameAt(settings_, scale_, stiffening); }
  // With what a runner holds (a manual count is never raised).
  int substepsPerFrame(double stiffening, const HeldSubsteps& held) const {
    const int planned = substepsPerFrame(stiffening);
    return automatic() ? std::max(planned, held.count()) : planned;
  }
  SubstepPlan plan(double stiffening, int maxSubsteps, const HeldSubsteps& held) const {
    return planSubsteps(settings_, substepsPerFrame(stiffening, held), maxSubsteps);
  }
  // The CPU runner's guard: the substep for the rest (`left` s) of the frame after a measurement
  // (the guard's stiffening: core::guardStiffening).
  double inFrameStableDt(double guardStiffening) const { return sim::inFrameStableDt(settings_, scale_, guardStiffening); }
  double inFrameStiffeningLimit(double dt) const { return sim::inFrameStiffeningLimit(settings_, scale_, dt); }
  double rowRiseScale(double largestRow) const { return sim::rowRiseScale(settings_, scale_, largestRow); }
  // Whether the in-frame guard may take the rows' rise (core::rowRiseStiffening) in a frame of `plan`
  // where its per-point bound would shorten the step: not in a frame past its cap, which already runs
  // in slow motion, so the guard keeps the per-point bound there (docs/DESIGN.md section 2: a 42x
  // stretched soft liver released under the viewer's cap gained 2 kJ in one frame at the rows' ratio).
  static bool gathersRows(const SubstepPlan& plan) { return !(plan.cap > 0 && plan.required > plan.cap); }
  double resplit(double dt, double left, double guardStiffening) const {
    return resplitDt(dt, left, sim::inFrameStableDt(settings_, scale_, guardStiffening));
  }
  // The GPU runner's guard: the same rule's scalars, which its substep clock evaluates in float.
  InFrameGuard guard() const { return inFrameGuard(settings_, scale_); }

 private:
  const Settings& settings_;
  StabilityScale scale_;
};

}  // namespace mfem::sim
