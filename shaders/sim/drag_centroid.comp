// Drag centroid (Settings::dragStiffness in src/sim/settings.h): one work group, before each FORCE
// substep while dragging. For the picked point p of the pick record it sums w_j m_j x_j and w_j m_j
// over p and its forward neighbours j (w_p = 1, w_j = W(|X_j - X_p|, h_p) / W(0, h_p), the weights
// FORCE gives them), and writes the weighted centroid c into the record. On the first dispatch of
// a grab (record.offset.w == 0) it also stores offset = c - x_p, so FORCE's pull
// k w_j (target + offset - c) starts at zero. Built with FORCE's variant defines (the kernel).
#include "../common/layout.glsl"
#include "../common/kernels.glsl"
#include "../common/point_response.glsl"

layout(local_size_x = MFEM_COMPUTE_GROUP) in;

layout(binding = MFEM_UNIT_SUPPORT_FIXED) uniform samplerBuffer supportFixed;  // (h, fixed, 0, 0)
layout(std430, binding = MFEM_SSBO_PICK) buffer PickRecord {
  uint distanceBits;
  uint index;
  uint depthBits;
  uint found;
  vec4 offset;    // xyz: c - x_p at the grab, w: 1 once set
  vec4 centre;  // xyz: c of the read set (not "centroid": a GLSL qualifier)
} record;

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
  record.centre = vec4(c, 0.0);
  if (record.offset.w == 0.0) record.offset = vec4(c - texelFetch(positions, int(record.index)).xyz, 1.0);
}
