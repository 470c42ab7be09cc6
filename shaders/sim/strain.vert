// Pass STRAIN (DESIGN.md section 3): one vertex per sample point i, rasterizer discarded.
// in:  the read set's position x_i (attribute), every x_j through a samplerBuffer, the forward
//      CSR (j, d_ij), volume V_i.
// out: G_i = -V_i F S - kv V_i (det F - 1) cof(F) as three columns g0, g1, g2 (captured interleaved,
//      48 bytes per point), with the 4th components: g0.w strain energy density (J/m^3),
//      g1.w von Mises of S (Pa), g2.w det F.
#include "../common/layout.glsl"
#include "../common/elasticity.glsl"

layout(location = MFEM_LOC_POSITION) in vec4 position;

layout(binding = MFEM_UNIT_POSITION) uniform samplerBuffer positions;
layout(binding = MFEM_UNIT_NEIGHBOURS) uniform usamplerBuffer neighbours;
layout(binding = MFEM_UNIT_NEIGHBOUR_OFFSET) uniform usamplerBuffer neighbourOffset;
layout(binding = MFEM_UNIT_POINT_A) uniform samplerBuffer pointA;

uniform float lambda;  // Lamé lambda, Pa
uniform float mu;      // Lamé mu, Pa
uniform float kv;      // volume stiffness, Pa

out vec4 g0;
out vec4 g1;
out vec4 g2;

void main() {
  int i = gl_VertexID;
  vec3 xi = position.xyz;
  mat3 F = mat3(0.0);
  int end = int(texelFetch(neighbourOffset, i + 1).x);
  for (int e = int(texelFetch(neighbourOffset, i).x); e < end; ++e) {
    uvec4 pair = texelFetch(neighbours, e);
    F += mlsGradientTerm(xi, texelFetch(positions, int(pair.w)).xyz, uintBitsToFloat(pair.xyz));
  }
  mat3 E = greenStrain(F);
  mat3 S = hookeStress(E, lambda, mu);
  mat3 G = forceMatrix(F, S, texelFetch(pointA, i).w, kv);
  g0 = vec4(G[0], strainEnergyDensity(F, E, lambda, mu, kv));
  g1 = vec4(G[1], vonMises(S));
  g2 = vec4(G[2], determinant(F));
}
