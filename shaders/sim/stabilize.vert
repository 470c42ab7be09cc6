// Pass STABILIZE (docs/DESIGN.md section 3; only while the tet stabilisation is on): one vertex per
// sample point p, rasterizer discarded, between STRAIN and FORCE of every substep. The GLSL twin of
// core::stabilizationForces: the tet term in pair form, one loop over the points q that share a tet
// with p (PointData::tetPairs), so no pass over the tets runs in a substep; then the shell penalty's
// force on p (core::shellForce), a loop over p's shell gather list reading pass SHELL_FIT's P_r.
// in:  G_p and every (F_q, u_q) record of pass STRAIN (F's columns, u in their w components), p's
//      tet pairs (q; (a_pq, w_pq), (c_pq, b_pq)): 6 texel fetches per pair.
// out: G'_p = G_p + k/4 S_p, S_p = sum_q (u_q - u_p) a_pq^T - w_pq / 4 (F_q - I) (= sum_{t at p} V_t D_t),
//      as g0, g1, g2 (captured interleaved, the layout of strain.vert, the w components copied: the
//      energy density is STRAIN's, without the stabilisation's share, which stabilize_energy.vert adds
//      when it is asked for), then (gl_NextBuffer) the tet force
//      tetForce = (-k (sum_q b_pq (u_q - u_p) - (F_q - I) c_pq + shell) N, 0) (= -k sum_{t at p} V_t D_t g_{t,p}
//      plus the shell force, shell = sum_{entries e of p} W_e (u_p - B_e^T P_r)).
#include "../common/layout.glsl"
#include "../common/shell_penalty.glsl"

layout(binding = MFEM_UNIT_FORCE_MATRIX) uniform samplerBuffer forceMatrices;  // STRAIN's G
layout(binding = MFEM_UNIT_TET_PAIR_OFFSET) uniform usamplerBuffer tetPairOffset;  // #N + 1
layout(binding = MFEM_UNIT_TET_PAIRS) uniform usamplerBuffer tetPairs;             // q
layout(binding = MFEM_UNIT_TET_PAIR_DATA) uniform samplerBuffer tetPairData;       // (a_pq, w_pq), (c_pq, b_pq)

uniform float stiffness;  // k = core::stabilizationModulus = 2 c mu, Pa

out vec4 g0;
out vec4 g1;
out vec4 g2;
out vec4 tetForce;

void main() {
  int p = gl_VertexID;
  vec3 up = vec3(texelFetch(gradients, 3 * p).w, texelFetch(gradients, 3 * p + 1).w, texelFetch(gradients, 3 * p + 2).w);
  mat3 S = mat3(0.0);
  vec3 h = vec3(0.0);
  int end = int(texelFetch(tetPairOffset, p + 1).x);
  for (int e = int(texelFetch(tetPairOffset, p).x); e < end; ++e) {
    int q = int(texelFetch(tetPairs, e).x);
    vec4 A = texelFetch(tetPairData, 2 * e), C = texelFetch(tetPairData, 2 * e + 1);
    vec4 f0 = texelFetch(gradients, 3 * q), f1 = texelFetch(gradients, 3 * q + 1), f2 = texelFetch(gradients, 3 * q + 2);
    vec3 du = vec3(f0.w, f1.w, f2.w) - up;
    mat3 Fq = mat3(f0.xyz, f1.xyz, f2.xyz) - mat3(1.0);
    S += outerProduct(du, A.xyz) - (0.25 * A.w) * Fq;
    h += C.w * du - Fq * C.xyz;
  }
  h += shellForceSum(p, up);
  vec4 G0 = texelFetch(forceMatrices, 3 * p), G1 = texelFetch(forceMatrices, 3 * p + 1),
       G2 = texelFetch(forceMatrices, 3 * p + 2);
  float quarter = 0.25 * stiffness;
  g0 = vec4(G0.xyz + quarter * S[0], G0.w);
  g1 = vec4(G1.xyz + quarter * S[1], G1.w);
  g2 = vec4(G2.xyz + quarter * S[2], G2.w);
  tetForce = vec4(-stiffness * h, 0.0);
}
