// The substep rule's stiffening (src/sim/core/stiffness_rows.h) of a per-point stiffening s_k: for
// each free point p,
//   g_p = scale_p (s_p weight_p |d_p| + sum_{k: p in N(k)} s_k weight_k |d_kp|),
// atomicMax-ed (float bits) into one word.
//   default: core::rowStiffening, max_p g_p, of the checked state, after watchdog.comp wrote every
//            point's stretchStiffening s_k, into the status block's stiffeningBits; the GPU solver's
//            next plan reads it.
//   MFEM_GUARD_ROWS: the in-frame guard's core::rowRiseStiffening, 1 + riseScale max_p (g_p - rest_p),
//            of the s_k STRAIN kept in the substep clock's per-point record (each point's stiffening
//            at its stretch one more substep on), into the clock slot's clockRowsBits; FORCE's
//            clockStep takes the lower of it and the per-point bound. Dispatched indirectly from the
//            slot's command, which STRAIN leaves at 0 groups unless some point's own bound would
//            shorten the step (SubstepClock::gatherRows).
#include "../common/layout.glsl"
#ifdef MFEM_GUARD_ROWS
#include "../common/substep_clock.glsl"
#else
#include "../common/status_block.glsl"
#endif

layout(local_size_x = MFEM_COMPUTE_GROUP) in;

layout(binding = MFEM_UNIT_SELF_VECTOR_VOLUME) uniform samplerBuffer selfVectorVolume;  // (d_i, V_i)
layout(binding = MFEM_UNIT_REVERSE) uniform usamplerBuffer reverseNeighbours;          // (bits of d_kp, k)
layout(binding = MFEM_UNIT_REVERSE_OFFSET) uniform usamplerBuffer reverseOffset;       // #N + 1
layout(binding = MFEM_UNIT_STIFFNESS_ROWS) uniform samplerBuffer stiffnessRows;        // (weight, scale, guard, rest)
#ifdef MFEM_GUARD_ROWS
float stiffeningOf(int k) { return clockGuardPoint[k].y; }
#else
layout(std430, binding = MFEM_SSBO_POINT_STIFFENING) readonly buffer PointStiffening { float pointStiffening[]; };
float stiffeningOf(int k) { return pointStiffening[k]; }
#endif

uniform int count;  // #points
#ifdef MFEM_GUARD_ROWS
uniform float riseScale;  // gamma, StepPolicy::rowRiseScale (finite, > 0)
#endif

void main() {
  int p = int(gl_GlobalInvocationID.x);
  if (p >= count) return;
  vec4 row = texelFetch(stiffnessRows, p);
  if (!(row.y > 0.0)) return;  // a fixed point: its rows are not the body's
  float g = stiffeningOf(p) * row.x * length(texelFetch(selfVectorVolume, p).xyz);
  int end = int(texelFetch(reverseOffset, p + 1).x);
  for (int e = int(texelFetch(reverseOffset, p).x); e < end; ++e) {
    uvec4 pair = texelFetch(reverseNeighbours, e);
    int k = int(pair.w);
    g += stiffeningOf(k) * texelFetch(stiffnessRows, k).x * length(uintBitsToFloat(pair.xyz));
  }
  g *= row.y;
#ifdef MFEM_GUARD_ROWS
  g = 1.0 + riseScale * max(0.0, g - row.w);  // >= 1, so its bits are never the slot's 0 (not gathered)
  if (!isinf(g) && !isnan(g)) atomicMax(clockRowsBits[clockSlot], floatBitsToUint(g));
#else
  if (g >= 0.0 && !isinf(g)) atomicMax(stiffeningBits, floatBitsToUint(g));
#endif
}
