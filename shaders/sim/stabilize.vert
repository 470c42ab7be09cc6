// Pass STABILIZE (docs/DESIGN.md section 3; only while the tet stabilisation is on): one vertex per
// sample point p, rasterizer discarded, between STRAIN and FORCE of every substep. The GLSL twin of
// core::stabilizationForces: the tet term in pair form, one loop over the points q that share a tet
// with p (PointData::tetPairs), so no pass over the tets runs in a substep.
// in:  G_p and every F_q of pass STRAIN, the read set's positions and the rest positions, p's tet
//      pairs (q; a_pq, c_pq, b_pq, W_pq in four texels, PointData::tetPairA/C/W).
// out: G'_p = G_p + k S_p, S_p = sum_q (u_q - u_p) a_pq^T - (F_q - I) W_pq (= sum_{t at p} V_t D_t M_{t,p}^T),
//      as g0, g1, g2 (captured interleaved, the layout of strain.vert, the w components copied: the
//      energy density is STRAIN's, without the stabilisation's share, which stabilize_energy.vert adds
//      when it is asked for), then (gl_NextBuffer) the tet force
//      tetForce = (-k sum_q b_pq (u_q - u_p) - (F_q - I) c_pq N, 0) (= -k sum_{t at p} V_t D_t g_{t,p}).
#include "../common/layout.glsl"
#include "../common/point_response.glsl"

layout(binding = MFEM_UNIT_FORCE_MATRIX) uniform samplerBuffer forceMatrices;  // STRAIN's G
layout(binding = MFEM_UNIT_GRADIENT) uniform samplerBuffer gradients;          // STRAIN's F_q columns
layout(binding = MFEM_UNIT_TET_PAIR_OFFSET) uniform usamplerBuffer tetPairOffset;  // #N + 1
layout(binding = MFEM_UNIT_TET_PAIRS) uniform usamplerBuffer tetPairs;             // q
layout(binding = MFEM_UNIT_TET_PAIR_DATA) uniform samplerBuffer tetPairData;
// 4 texels per pair: (a_pq, W[0][0]), (c_pq, b_pq), (W[0][1], W[0][2], W[1][0], W[1][1]),
// (W[1][2], W[2][0], W[2][1], W[2][2]) (W column-major, as glm and GLSL index it).

uniform float stiffness;  // k = core::stabilizationModulus = 2 c mu, Pa

out vec4 g0;
out vec4 g1;
out vec4 g2;
out vec4 tetForce;

void main() {
  int p = gl_VertexID;
  vec3 up = displacement(p);
  mat3 S = mat3(0.0);
  vec3 h = vec3(0.0);
  int end = int(texelFetch(tetPairOffset, p + 1).x);
  for (int e = int(texelFetch(tetPairOffset, p).x); e < end; ++e) {
    int q = int(texelFetch(tetPairs, e).x);
    vec4 A = texelFetch(tetPairData, 4 * e), C = texelFetch(tetPairData, 4 * e + 1),
         W1 = texelFetch(tetPairData, 4 * e + 2), W2 = texelFetch(tetPairData, 4 * e + 3);
    mat3 W = mat3(A.w, W1.xy, W1.zw, W2.x, W2.yzw);
    vec3 du = displacement(q) - up;
    mat3 Fq = mat3(texelFetch(gradients, 3 * q).xyz, texelFetch(gradients, 3 * q + 1).xyz,
                   texelFetch(gradients, 3 * q + 2).xyz) - mat3(1.0);
    S += outerProduct(du, A.xyz) - Fq * W;
    h += C.w * du - Fq * C.xyz;
  }
  vec4 G0 = texelFetch(forceMatrices, 3 * p), G1 = texelFetch(forceMatrices, 3 * p + 1),
       G2 = texelFetch(forceMatrices, 3 * p + 2);
  g0 = vec4(G0.xyz + stiffness * S[0], G0.w);
  g1 = vec4(G1.xyz + stiffness * S[1], G1.w);
  g2 = vec4(G2.xyz + stiffness * S[2], G2.w);
  tetForce = vec4(-stiffness * h, 0.0);
}
