// Numerical watchdog: flags the read set when any position or velocity is non-finite
// (MFEM_STATUS_NONFINITE) or any speed exceeds speedLimit (MFEM_STATUS_TOO_FAST), by atomicOr into
// the status word. The caller clears the word before the dispatch; nothing else is written.
#include "../common/layout.glsl"

layout(local_size_x = MFEM_COMPUTE_GROUP) in;

layout(binding = MFEM_UNIT_POSITION) uniform samplerBuffer positions;
layout(binding = MFEM_UNIT_VELOCITY) uniform samplerBuffer velocities;
layout(std430, binding = MFEM_SSBO_STATUS) buffer Status { uint status; };

uniform int count;         // #points
uniform float speedLimit;  // m/s

void main() {
  int i = int(gl_GlobalInvocationID.x);
  if (i >= count) return;
  vec3 x = texelFetch(positions, i).xyz;
  vec3 v = texelFetch(velocities, i).xyz;
  if (any(isnan(x)) || any(isinf(x)) || any(isnan(v)) || any(isinf(v)))
    atomicOr(status, MFEM_STATUS_NONFINITE);
  else if (dot(v, v) > speedLimit * speedLimit)
    atomicOr(status, MFEM_STATUS_TOO_FAST);
}
