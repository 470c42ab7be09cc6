// Drag centroid (Settings::dragStiffness in src/sim/core/settings.h): one work group, before each FORCE
// substep while dragging. For the picked point p of the pick record it sums w_j m_j x_j and w_j m_j
// over p and its forward neighbours j (w_p = 1, w_j = W(|X_j - X_p|, h_p) / W(0, h_p), the weights
// FORCE gives them), and writes the weighted centroid c into the record. On the first dispatch of
// a grab (record.offsetSet == 0) it also adds c - x_p to the offset (0, or x_p - x_shown from a pick
// among shown vertices), so FORCE's pull k w_j (target + offset - c) starts at target - x_shown:
// zero along the ray. Built with FORCE's variant defines (the kernel).
#include "../common/layout.glsl"
#include "../common/kernels.glsl"
#include "../common/point_response.glsl"
#define MFEM_PICK_RECORD_STORAGE
#include "../common/pick_record.glsl"

layout(local_size_x = MFEM_COMPUTE_GROUP) in;

layout(binding = MFEM_UNIT_SUPPORT_FIXED) uniform samplerBuffer supportFixed;  // (h, fixed, 0, 0)

shared vec4 partial[MFEM_COMPUTE_GROUP];

void main() {
  uint local = gl_LocalInvocationID.x;
  bool found = record.found != 0u;
  vec4 sum = vec4(0.0);
  if (found) {
    int p = int(record.index);
    vec4 restP = texelFetch(restPositionMass, p);
    float h = texelFetch(supportFixed, p).x;
    if (local == 0u) sum = restP.w * vec4(texelFetch(positions, p).xyz, 1.0);
    int end = int(texelFetch(neighbourOffset, p + 1).x);
    for (int e = int(texelFetch(neighbourOffset, p).x) + int(local); e < end; e += MFEM_COMPUTE_GROUP) {
      int j = int(texelFetch(neighbours, e).w);
      vec4 restJ = texelFetch(restPositionMass, j);
      float wm = dragWeight(distance(restJ.xyz, restP.xyz), h) * restJ.w;
      sum += wm * vec4(texelFetch(positions, j).xyz, 1.0);
    }
  }
  partial[local] = sum;
  barrier();
  for (uint s = MFEM_COMPUTE_GROUP / 2u; s > 0u; s >>= 1) {
    if (local < s) partial[local] += partial[local + s];
    barrier();
  }
  if (local != 0u || !found) return;
  vec3 c = partial[0].xyz / partial[0].w;
  record.centre = c;
  if (record.offsetSet == 0u) {
    record.offset += c - texelFetch(positions, int(record.index)).xyz;
    record.offsetSet = 1u;
  }
}
