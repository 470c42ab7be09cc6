// The substep clock's storage block and rule (src/sim/gpu/substep_clock.h), shared by STRAIN (writes
// the stiffening) and FORCE (turns it into the substep's dt and advances the clock). Two slots, so
// that no pass of its own runs: substep s reads slot clockSlot = s % 2, and FORCE's vertex 0 writes
// the next substep's slot, which no invocation of the same draw reads.
#ifndef MFEM_SUBSTEP_CLOCK_GLSL
#define MFEM_SUBSTEP_CLOCK_GLSL

#include "layout.glsl"

layout(std430, binding = MFEM_SSBO_CLOCK) buffer SubstepClock {
  uint clockStiffeningBits[2];  // the guard's per-point stiffening of substep s's STRAIN (core::guardStiffening), float bits (0 = none yet)
  float clockDt[2];             // the step before substep s (the plan's for the first), s
  float clockElapsed[2];        // time the frame simulated before substep s, s
  float clockFraction;          // time simulated over the frame's planned time, after its last FORCE (1: a full frame)
  uint clockPadding;
  uint clockRowsBits[2];        // the rows' rise of the records' stiffenings (core::rowRiseStiffening), float bits (0 = not gathered)
  uint clockRowsDispatch[6];    // per slot a DispatchIndirectCommand {x, y, z} of the rows' gather: x = 0 unless STRAIN asked for it
  vec2 clockGuardPoint[];       // per point: (stretch of its last STRAIN, stretchStiffening of its clockGuardStretch)
};

uniform int clockSlot;  // s % 2 of this substep

// STRAIN's (SubstepClock::setStrainRule, once per frame): the per-point stiffening above which the
// step would have to shorten (sim::inFrameStiffeningLimit at the plan's dt), and the rows' gather's
// work-group count, which STRAIN writes into its slot's dispatch command when some point is above.
uniform float clockRowsAbove;
uniform uint clockRowsGroups;

// sim::guardStretch (src/sim/core/step_policy.h): the stretch one more substep at the rate of the
// last one would reach; the guard bounds the stiffness over the substep it lets run.
float clockGuardStretch(float stretch, float previous) { return stretch + max(0.0, stretch - previous); }

// The in-frame rule's scalars (SubstepClock::setRule, FORCE only).
uniform float clockPlanDt;     // the plan's substep, s (never exceeded)
uniform float clockFrameTime;  // plan.count * plan.dt, s
uniform bool clockGeometric;   // SubstepRule::Geometric, else Spectral
uniform float clockRestOmegaSquared;  // omega_max^2 at rest, 1/s^2 (StabilityScale)
uniform float clockDragOmegaSquared;  // settings.drag ? dragStiffness : 0, 1/s^2
uniform float clockDamping;           // c, 1/s
uniform float clockSpectralSafety;
uniform float clockCflSafety;
uniform float clockMinSpacing;        // a, m (StabilityScale)
uniform float clockPWaveSpeed;        // c_p at rest, m/s

// sim::stableDtAt (src/sim/core/step_policy.cpp; the same formulas, in float; clockPlanDt where
// nothing oscillates).
float clockStableDt(float stiffening) {
  if (clockGeometric) return clockCflSafety * clockMinSpacing / (clockPWaveSpeed * sqrt(stiffening));
  float omega2 = clockRestOmegaSquared * stiffening + clockDragOmegaSquared;
  float c = clockDamping;
  if (!(omega2 > 0.0)) return clockPlanDt;
  return clockSpectralSafety * (sqrt(c * c + 4.0 * omega2) - c) / omega2;
}

// This substep's dt = min(plan dt, the last substep's dt, the stable step at the stiffening STRAIN
// measured), within the frame time left; every FORCE invocation computes the same value. Within a
// frame the step only shortens, as the CPU's re-split only splits finer: a step that lengthened
// again as the state swung back followed it through each fast oscillation and pumped energy into
// it (the folded corotated block of REPORT section 4 ended at |det F - 1| 1.5 after 5 s;
// GpuSolverTest.ClockNeverLengthensAStepWithinTheFrame).
float clockStep() {
  // The per-point bound, or the rows' rise where STRAIN asked for it and it is lower; 0 bits:
  // nothing measured.
  float stiffening = uintBitsToFloat(clockStiffeningBits[clockSlot]);
  uint rows = clockRowsBits[clockSlot];
  if (rows != 0u) stiffening = min(stiffening, uintBitsToFloat(rows));
  stiffening = max(1.0, stiffening);
  float dt = min(min(clockPlanDt, clockDt[clockSlot]), clockStableDt(stiffening));
  // The plan's count of substeps of at most planDt never overruns the frame; the clamp only guards
  // the float sum of elapsed (a relative slack, so a full-length substep is never clipped by rounding).
  float left = clockFrameTime - clockElapsed[clockSlot];
  if (left < dt * (1.0 - 1e-4)) dt = max(left, 0.0);
  return dt;
}

// One invocation (FORCE's vertex 0) after clockStep: the next substep's slot gets this dt, the
// elapsed time, a cleared stiffening and no rows' gather; the fraction follows.
void clockAdvance(float dt) {
  int next = 1 - clockSlot;
  float elapsed = clockElapsed[clockSlot] + dt;
  clockDt[next] = dt;
  clockElapsed[next] = elapsed;
  clockFraction = clockFrameTime > 0.0 ? elapsed / clockFrameTime : 1.0;
  clockStiffeningBits[next] = 0u;
  clockRowsBits[next] = 0u;
  clockRowsDispatch[3 * next] = 0u;
}

#endif
