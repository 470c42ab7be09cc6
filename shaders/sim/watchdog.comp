// Numerical watchdog: flags the read set when any position or velocity is non-finite
// (MFEM_STATUS_NONFINITE) or any speed exceeds speedLimit (MFEM_STATUS_TOO_FAST), by atomicOr into
// the status word, and measures the largest principal stretch of any point's F (atomicMax of its
// float bits: non-negative floats order like their bits), which the GPU solver's substep rule
// uses as the CPU one does. The caller clears both words before the dispatch.
#include "../common/layout.glsl"
#include "../common/elasticity.glsl"

layout(local_size_x = MFEM_COMPUTE_GROUP) in;

layout(binding = MFEM_UNIT_POSITION) uniform samplerBuffer positions;
layout(binding = MFEM_UNIT_VELOCITY) uniform samplerBuffer velocities;
layout(binding = MFEM_UNIT_NEIGHBOURS) uniform usamplerBuffer neighbours;
layout(binding = MFEM_UNIT_NEIGHBOUR_OFFSET) uniform usamplerBuffer neighbourOffset;
layout(std430, binding = MFEM_SSBO_STATUS) buffer Status {
  uint status;
  uint stretchBits;  // largest principal stretch, float bits
};

uniform int count;         // #points
uniform float speedLimit;  // m/s

void main() {
  int i = int(gl_GlobalInvocationID.x);
  if (i >= count) return;
  vec3 x = texelFetch(positions, i).xyz;
  vec3 v = texelFetch(velocities, i).xyz;
  if (any(isnan(x)) || any(isinf(x)) || any(isnan(v)) || any(isinf(v))) {
    atomicOr(status, MFEM_STATUS_NONFINITE);
    return;
  }
  if (dot(v, v) > speedLimit * speedLimit) atomicOr(status, MFEM_STATUS_TOO_FAST);
  mat3 F = mat3(0.0);  // as strain.vert
  int end = int(texelFetch(neighbourOffset, i + 1).x);
  for (int e = int(texelFetch(neighbourOffset, i).x); e < end; ++e) {
    uvec4 pair = texelFetch(neighbours, e);
    F += mlsGradientTerm(x, texelFetch(positions, int(pair.w)).xyz, uintBitsToFloat(pair.xyz));
  }
  float stretch = maxPrincipalStretch(F);
  if (stretch >= 0.0 && !isinf(stretch)) atomicMax(stretchBits, floatBitsToUint(stretch));
}
