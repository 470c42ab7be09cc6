// Pass STRAIN (docs/DESIGN.md section 3): one vertex per sample point i, rasterizer discarded.
// in:  the read set's position x_i (attribute), every x_j and the forward CSR (j, d_ij) through
//      point_response.glsl's samplers, volume V_i.
// out: G_i = -V_i P(F) - kv V_i (det F - 1) cof(F) as three columns g0, g1, g2 (captured interleaved,
//      48 bytes per point), with the 4th components: g0.w strain energy density (J/m^3),
//      g1.w von Mises of the model's stress (Pa), g2.w det F.
//      MFEM_MATERIAL_MODEL: the MaterialModel as an integer (elasticity.glsl kModel*; absent: StVK).
//      MFEM_STABILIZE (the tet stabilisation is on): also F_i as three columns gradient0..2 with
//      u_i = x_i - X_i in their w components (column c's w = u_i[c]), captured interleaved into the
//      second buffer (after gl_NextBuffer), for passes STABILIZE and TET: one record per point
//      holds all they read of it.
//      MFEM_SHELL_FIT_IN_STRAIN (stabilised, a body with few shell points, Stabilization): a shell
//      point also runs pass SHELL_FIT's fit from the read set's positions and writes its stencil's
//      predictions (writeShellPredictions), so that no dispatch of its own runs.
//      clocked (the automatic substep rule): also atomicMax-es the point's guard stiffening
//      r_i stretchStiffening(equivalentStretch(F)) (core::guardStiffening; float bits: non-negative
//      floats order like their bits) into the substep clock's slot, keeps its stretch and its
//      stiffening at clockGuardStretch (one more substep on) in the clock's per-point record, and,
//      above clockRowsAbove, asks for the rows' rise (row_stiffening.comp's MFEM_GUARD_ROWS variant,
//      an indirect dispatch of 0 groups otherwise), for FORCE's clockStep.
#include "../common/layout.glsl"
#include "../common/point_response.glsl"
#include "../common/substep_clock.glsl"
#ifdef MFEM_SHELL_FIT_IN_STRAIN
#define MFEM_SHELL_PREDICTION_WRITER
#include "../common/shell_penalty.glsl"
#endif

#ifndef MFEM_MATERIAL_MODEL
#define MFEM_MATERIAL_MODEL 0
#endif

layout(location = MFEM_LOC_POSITION) in vec4 position;

layout(binding = MFEM_UNIT_SELF_VECTOR_VOLUME) uniform samplerBuffer selfVectorVolume;  // (d_i, V_i)
layout(binding = MFEM_UNIT_STIFFNESS_ROWS) uniform samplerBuffer stiffnessRows;  // (weight, scale, guard r_i, rest)

uniform float lambda;  // Lamé lambda, Pa
uniform float mu;      // Lamé mu, Pa
uniform float kv;      // volume stiffness, Pa
uniform bool clocked;  // measure the stiffening for the substep clock (false: the clock is not used)

out vec4 g0;
out vec4 g1;
out vec4 g2;
#ifdef MFEM_STABILIZE
out vec4 gradient0;
out vec4 gradient1;
out vec4 gradient2;
#endif

void main() {
  int i = gl_VertexID;
  mat3 F = deformationGradient(i, position.xyz);
  PointResponse r = pointResponse(F, texelFetch(selfVectorVolume, i).w, MFEM_MATERIAL_MODEL, lambda, mu, kv);
  g0 = vec4(r.forceMatrix[0], r.energyDensity);
  g1 = vec4(r.forceMatrix[1], r.vonMises);
  g2 = vec4(r.forceMatrix[2], r.detF);
  if (clocked && r.stretch >= 0.0 && !isinf(r.stretch)) {  // a non-finite state is the watchdog's
    // core::guardStiffening: this point's share r_i of the spectrum times its own stiffening; the
    // rows' rise takes its stiffening at the stretch one more substep would reach (clockGuardStretch)
    float own = stretchStiffening(MFEM_MATERIAL_MODEL, lambda, mu, kv, r.stretch);
    float grown = clockGuardStretch(r.stretch, clockGuardPoint[i].x);  // most points do not grow
    clockGuardPoint[i] = vec2(r.stretch, grown > r.stretch ? stretchStiffening(MFEM_MATERIAL_MODEL, lambda, mu, kv, grown) : own);
    float s = texelFetch(stiffnessRows, i).z * own;
    uint bits = floatBitsToUint(s);
    if (bits > clockStiffeningBits[clockSlot]) atomicMax(clockStiffeningBits[clockSlot], bits);  // the word only grows: most skip the atomic
    if (s > clockRowsAbove) clockRowsDispatch[3 * clockSlot] = clockRowsGroups;  // the step would shorten: gather the rows
  }
#ifdef MFEM_STABILIZE
  vec3 u = position.xyz - texelFetch(restPositionMass, i).xyz;  // as displacement(i) reads it
  gradient0 = vec4(F[0], u.x);
  gradient1 = vec4(F[1], u.y);
  gradient2 = vec4(F[2], u.z);
#endif
#ifdef MFEM_SHELL_FIT_IN_STRAIN
  int shell = shellPointOf(i);
  if (shell >= 0) writeShellPredictions(shell);
#endif
}
