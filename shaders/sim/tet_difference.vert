// Pass TET (docs/DESIGN.md section 3; only while the tet stabilisation is on): one vertex per render
// tet t, rasterizer discarded. The GLSL twin of cpu::tetDifference.
// in:  t's corners, rest gradients g_a and volume V_t; the corners' (F, u) records of pass STRAIN
//      (F's columns, u = x - X in their w components).
// out: VD_t = V_t (F_t - Fbar_t) as three columns vd0, vd1, vd2 (captured interleaved, 48 bytes per
//      tet, w 0), F_t = I + sum_a u_a g_a^T, Fbar_t = 1/4 sum_a F_a.
#include "../common/layout.glsl"

layout(binding = MFEM_UNIT_TET_CORNERS) uniform usamplerBuffer tetCorners;
layout(binding = MFEM_UNIT_TET_GRADIENT_VOLUME) uniform samplerBuffer tetGradientVolume;  // (g_a, V_t)
layout(binding = MFEM_UNIT_GRADIENT) uniform samplerBuffer gradients;                     // (F_i column c, u_i[c])

out vec4 vd0;
out vec4 vd1;
out vec4 vd2;

void main() {
  int t = gl_VertexID;
  uvec4 corners = texelFetch(tetCorners, t);
  // F_t - I and sum_a (F_a - I): the identities cancel before anything is rounded near 1.
  mat3 tetGrad = mat3(0.0), cornerGrads = mat3(0.0);
  float volume = 0.0;
  for (int a = 0; a < 4; ++a) {
    int c = int(corners[a]);
    vec4 gv = texelFetch(tetGradientVolume, 4 * t + a);
    volume = gv.w;
    vec4 f0 = texelFetch(gradients, 3 * c), f1 = texelFetch(gradients, 3 * c + 1), f2 = texelFetch(gradients, 3 * c + 2);
    tetGrad += outerProduct(vec3(f0.w, f1.w, f2.w), gv.xyz);
    cornerGrads += mat3(f0.xyz, f1.xyz, f2.xyz) - mat3(1.0);
  }
  mat3 vd = volume * (tetGrad - 0.25 * cornerGrads);
  vd0 = vec4(vd[0], 0.0);
  vd1 = vec4(vd[1], 0.0);
  vd2 = vec4(vd[2], 0.0);
}
