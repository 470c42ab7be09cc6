// Numerical watchdog: flags the read set when any position or velocity is non-finite
// (MFEM_STATUS_NONFINITE) or any speed exceeds speedLimit (MFEM_STATUS_TOO_FAST), by atomicOr into
// `status`, measures the largest principal stretch of any point's F (atomicMax of its float bits
// into `stretchBits`: non-negative floats order like their bits) and writes each point's
// stretchStiffening into pointStiffening, which row_stiffening.comp then gathers into the substep
// rule's stiffening (core::rowStiffening), as the CPU solver does. The caller clears the status
// block before the dispatch.
#include "../common/layout.glsl"
#include "../common/status_block.glsl"
#include "../common/point_response.glsl"

layout(local_size_x = MFEM_COMPUTE_GROUP) in;

layout(binding = MFEM_UNIT_VELOCITY) uniform samplerBuffer velocities;

layout(std430, binding = MFEM_SSBO_POINT_STIFFENING) writeonly buffer PointStiffening { float pointStiffening[]; };

uniform int count;         // #points
uniform float speedLimit;  // m/s
uniform float lambda, mu, kv;  // the material (sim::StiffeningMaterial), Pa
uniform int model;             // glslId(material.model)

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
  float stretch = equivalentStretch(deformationGradient(i, x));
  if (stretch >= 0.0 && !isinf(stretch)) atomicMax(stretchBits, floatBitsToUint(stretch));
  pointStiffening[i] = stretchStiffening(model, lambda, mu, kv, stretch);
}
