// Pass STABILIZE_ENERGY (docs/DESIGN.md section 3; only while the tet stabilisation is on and the
// strain energy is asked for, once per frame after the substeps, from pass TET's VD_t of the last
// substep's strain state): one vertex per sample point p, rasterizer discarded. The GLSL twin of
// cpu::stabilizationResponse.
// in:  G_p of pass STRAIN, V_p, the point -> tet CSR (4 t + a), each tet's g_a and V_t, VD_t of pass TET.
// out: G'_p = G_p + k/4 sum_{t at p} VD_t as g0, g1, g2 (captured interleaved, the layout of
//      strain.vert: g0.w = strain energy density plus p's share (k/8 sum |VD_t|^2 / V_t) / V_p of the
//      stabilisation energy, g1.w, g2.w copied), then (gl_NextBuffer) the tet force
//      tetForce = (-k sum_{t at p} VD_t g_{t,p} N, 0): what stabilize.vert wrote, up to rounding,
//      with the energy. Degenerate and shell tets (V_t = 0) are skipped. The shell penalty adds its
//      force (as in STABILIZE, from the last SHELL_FIT's P) and, at a shell point, its energy
//      (core::shellEnergy, the fit recomputed from STRAIN's records).
#include "../common/layout.glsl"
#include "../common/shell_penalty.glsl"

layout(binding = MFEM_UNIT_FORCE_MATRIX) uniform samplerBuffer forceMatrices;        // STRAIN's G
layout(binding = MFEM_UNIT_SELF_VECTOR_VOLUME) uniform samplerBuffer selfVectorVolume;  // (d_p, V_p)
layout(binding = MFEM_UNIT_POINT_TET_OFFSET) uniform usamplerBuffer pointTetOffset;    // #N + 1
layout(binding = MFEM_UNIT_POINT_TETS) uniform usamplerBuffer pointTets;               // 4 t + a
layout(binding = MFEM_UNIT_TET_GRADIENT_VOLUME) uniform samplerBuffer tetGradientVolume;  // (g_a, V_t)
layout(binding = MFEM_UNIT_TET_DIFFERENCE) uniform samplerBuffer tetDifferences;          // VD_t columns

uniform float stiffness;  // k = core::stabilizationModulus = 2 c mu, Pa

out vec4 g0;
out vec4 g1;
out vec4 g2;
out vec4 tetForce;

void main() {
  int p = gl_VertexID;
  mat3 sum = mat3(0.0);
  vec3 h = vec3(0.0);
  float squared = 0.0;  // sum |VD_t|^2 / V_t
  int end = int(texelFetch(pointTetOffset, p + 1).x);
  for (int e = int(texelFetch(pointTetOffset, p).x); e < end; ++e) {
    int entry = int(texelFetch(pointTets, e).x);  // 4 t + a, also the texel of (g_a, V_t)
    vec4 gv = texelFetch(tetGradientVolume, entry);
    if (!(gv.w > 0.0)) continue;
    int t = entry / 4;
    mat3 vd = mat3(texelFetch(tetDifferences, 3 * t).xyz, texelFetch(tetDifferences, 3 * t + 1).xyz,
                   texelFetch(tetDifferences, 3 * t + 2).xyz);
    sum += vd;
    h += vd * gv.xyz;
    squared += (dot(vd[0], vd[0]) + dot(vd[1], vd[1]) + dot(vd[2], vd[2])) / gv.w;
  }
  vec4 G0 = texelFetch(forceMatrices, 3 * p), G1 = texelFetch(forceMatrices, 3 * p + 1),
       G2 = texelFetch(forceMatrices, 3 * p + 2);
  float energy = 0.125 * stiffness * squared;  // 1/4 of each tet's 1/2 k V |D|^2, J
  vec3 up = shellDisplacement(p);
  h += shellForceSum(p, up);
  int r = shellPointOf(p);
  if (r >= 0) energy += stiffness * shellEnergy(r);
  g0 = vec4(G0.xyz + 0.25 * stiffness * sum[0], G0.w + energy / texelFetch(selfVectorVolume, p).w);
  g1 = vec4(G1.xyz + 0.25 * stiffness * sum[1], G1.w);
  g2 = vec4(G2.xyz + 0.25 * stiffness * sum[2], G2.w);
  tetForce = vec4(-stiffness * h, 0.0);
}
