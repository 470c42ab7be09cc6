// The substep clock (src/sim/gpu/substep_clock.h): one invocation after each substep's STRAIN (and
// the stabilisation passes). From the largest stretch STRAIN measured it computes the stable step
// of sim::stableDt (src/sim/core/step_policy.cpp; same names, same formulas, in float), then this substep's
//   dt = min(planDt, stableDt(stretch), frameTime - elapsed)
// for FORCE, advances the elapsed time and clears the stretch for the next substep's STRAIN.
#include "../common/layout.glsl"
#include "../common/substep_clock.glsl"
#include "../common/elasticity.glsl"

layout(local_size_x = 1) in;

uniform float planDt;     // the plan's substep, s (never exceeded)
uniform float frameTime;  // plan.count * plan.dt, s
uniform bool geometric;   // SubstepRule::Geometric, else Spectral
// The rule's scalars (sim::stableDt): material, stability scale, safety factors.
uniform float lambda, mu, kv;     // Lamé parameters and volume stiffness, Pa
uniform int model;                // glslId(material.model) (elasticity.glsl kModel*)
uniform float restOmegaSquared;   // omega_max^2 at rest, 1/s^2 (StabilityScale)
uniform float dragOmegaSquared;   // settings.drag ? dragStiffness : 0, 1/s^2
uniform float damping;            // c, 1/s
uniform float spectralSafety;
uniform float cflSafety;
uniform float minSpacing;         // a, m (StabilityScale)
uniform float pWaveSpeed;         // c_p at rest, m/s

// sim::stretchStiffening: the bound on the tangent modulus at stretch s over the rest P-wave modulus.
float stretchStiffening(float maxStretch) {
  const float kRoundingSlack = 1e-6;  // F of the rest state is I up to the float MLS sum's rounding
  if (!(maxStretch > 1.0 + kRoundingSlack)) return 1.0;
  float e = maxStretch * maxStretch - 1.0;  // max_i |sigma_i^2 - 1|
  float elastic = lambda + 2.0 * mu;
  float volumeChange = max(pow(1.0 + e, 1.5) - 1.0, 1.0 - pow(max(0.0, 1.0 - e), 1.5));
  float volume = (1.0 + e) * (1.0 + e) + sqrt(1.0 + e) * volumeChange;
  return (elastic * modelStiffening(model, lambda, mu, e) + kv * volume) / (elastic + kv);
}

// sim::stableDt (planDt where nothing oscillates).
float stableDt(float maxStretch) {
  float stiffening = stretchStiffening(maxStretch);
  if (geometric) return cflSafety * minSpacing / (pWaveSpeed * sqrt(stiffening));
  float omega2 = restOmegaSquared * stiffening + dragOmegaSquared;
  float c = damping;
  if (!(omega2 > 0.0)) return planDt;
  return spectralSafety * (sqrt(c * c + 4.0 * omega2) - c) / omega2;
}

void main() {
  float stretch = max(1.0, uintBitsToFloat(clockStretchBits));  // 0 bits: nothing measured
  float dt = min(planDt, stableDt(stretch));
  // The plan's count of substeps of at most planDt never overruns the frame; the clamp only guards
  // the float sum of elapsed (a relative slack, so a full-length substep is never clipped by rounding).
  float left = frameTime - clockElapsed;
  if (left < dt * (1.0 - 1e-4)) dt = max(left, 0.0);
  clockDt = dt;
  clockElapsed += dt;
  clockFraction = frameTime > 0.0 ? clockElapsed / frameTime : 1.0;
  clockStretchBits = 0u;
}
