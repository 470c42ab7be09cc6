// The substep clock (src/sim/gpu/substep_clock.h): one invocation after each substep's STRAIN (and
// the stabilisation passes). From the stiffening STRAIN measured (core::guardStiffening) it computes
// the stable step of sim::stableDtAt (src/sim/core/step_policy.cpp; same names, same formulas, in
// float), then this substep's
//   dt = min(planDt, the last substep's dt, stableDt(stiffening), frameTime - elapsed)
// for FORCE, advances the elapsed time and clears the stiffening for the next substep's STRAIN.
// Within a frame the step only shortens, as the CPU's re-split only splits finer: a step that
// lengthened again as the state swung back followed it through each fast oscillation and pumped
// energy into it (the folded corotated block of REPORT section 4 ended at |det F - 1| 1.5 after 5 s;
// GpuSolverTest.ClockNeverLengthensAStepWithinTheFrame).
#include "../common/layout.glsl"
#include "../common/substep_clock.glsl"

layout(local_size_x = 1) in;

uniform float planDt;     // the plan's substep, s (never exceeded)
uniform float frameTime;  // plan.count * plan.dt, s
uniform bool geometric;   // SubstepRule::Geometric, else Spectral
// The rule's scalars (sim::stableDtAt): stability scale, safety factors.
uniform float restOmegaSquared;   // omega_max^2 at rest, 1/s^2 (StabilityScale)
uniform float dragOmegaSquared;   // settings.drag ? dragStiffness : 0, 1/s^2
uniform float damping;            // c, 1/s
uniform float spectralSafety;
uniform float cflSafety;
uniform float minSpacing;         // a, m (StabilityScale)
uniform float pWaveSpeed;         // c_p at rest, m/s

// sim::stableDtAt (planDt where nothing oscillates).
float stableDt(float stiffening) {
  if (geometric) return cflSafety * minSpacing / (pWaveSpeed * sqrt(stiffening));
  float omega2 = restOmegaSquared * stiffening + dragOmegaSquared;
  float c = damping;
  if (!(omega2 > 0.0)) return planDt;
  return spectralSafety * (sqrt(c * c + 4.0 * omega2) - c) / omega2;
}

void main() {
  float stiffening = max(1.0, uintBitsToFloat(clockStiffeningBits));  // 0 bits: nothing measured
  float dt = min(min(planDt, clockDt), stableDt(stiffening));  // clockDt: beginFrame's planDt, then the last substep's
  // The plan's count of substeps of at most planDt never overruns the frame; the clamp only guards
  // the float sum of elapsed (a relative slack, so a full-length substep is never clipped by rounding).
  float left = frameTime - clockElapsed;
  if (left < dt * (1.0 - 1e-4)) dt = max(left, 0.0);
  clockDt = dt;
  clockElapsed += dt;
  clockFraction = frameTime > 0.0 ? clockElapsed / frameTime : 1.0;
  clockStiffeningBits = 0u;
}
