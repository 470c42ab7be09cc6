// The substep rule's stiffening of the checked state (core::rowStiffening, src/sim/core/stiffness_rows.h),
// after watchdog.comp wrote every point's stretchStiffening s_k: for each free point p,
//   g_p = scale_p (s_p weight_p |d_p| + sum_{k: p in N(k)} s_k weight_k |d_kp|),
// atomicMax-ed (float bits) into the status block's stiffeningBits; the GPU solver's next plan reads it.
#include "../common/layout.glsl"
#include "../common/status_block.glsl"

layout(local_size_x = MFEM_COMPUTE_GROUP) in;

layout(binding = MFEM_UNIT_SELF_VECTOR_VOLUME) uniform samplerBuffer selfVectorVolume;  // (d_i, V_i)
layout(binding = MFEM_UNIT_REVERSE) uniform usamplerBuffer reverseNeighbours;          // (bits of d_kp, k)
layout(binding = MFEM_UNIT_REVERSE_OFFSET) uniform usamplerBuffer reverseOffset;       // #N + 1
layout(binding = MFEM_UNIT_STIFFNESS_ROWS) uniform samplerBuffer stiffnessRows;        // (weight, scale, guard, 0)
layout(std430, binding = MFEM_SSBO_POINT_STIFFENING) readonly buffer PointStiffening { float pointStiffening[]; };

uniform int count;  // #points

void main() {
  int p = int(gl_GlobalInvocationID.x);
  if (p >= count) return;
  vec4 row = texelFetch(stiffnessRows, p);
  if (!(row.y > 0.0)) return;  // a fixed point: its rows are not the body's
  float g = pointStiffening[p] * row.x * length(texelFetch(selfVectorVolume, p).xyz);
  int end = int(texelFetch(reverseOffset, p + 1).x);
  for (int e = int(texelFetch(reverseOffset, p).x); e < end; ++e) {
    uvec4 pair = texelFetch(reverseNeighbours, e);
    int k = int(pair.w);
    g += pointStiffening[k] * texelFetch(stiffnessRows, k).x * length(uintBitsToFloat(pair.xyz));
  }
  g *= row.y;
  if (g >= 0.0 && !isinf(g)) atomicMax(stiffeningBits, floatBitsToUint(g));
}
