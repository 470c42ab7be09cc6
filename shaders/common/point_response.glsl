// One sample point's response to the read set's positions, the GLSL twin of
// src/sim/cpu/point_response.h: deformationGradient from the forward neighbour lists, then
// elasticity.glsl's pointResponse. Declares the samplers it reads (globals, so every pass that
// includes it reads the same units): the read set's positions and the forward CSR.
#ifndef MFEM_POINT_RESPONSE_GLSL
#define MFEM_POINT_RESPONSE_GLSL

#include "layout.glsl"
#include "elasticity.glsl"

layout(binding = MFEM_UNIT_POSITION) uniform samplerBuffer positions;              // x_j, world m
layout(binding = MFEM_UNIT_NEIGHBOURS) uniform usamplerBuffer neighbours;          // (bits of d_ij, j)
layout(binding = MFEM_UNIT_NEIGHBOUR_OFFSET) uniform usamplerBuffer neighbourOffset;  // #N + 1

// F_i = sum_{j in N(i)} (x_j - x_i) d_ij^T (Eq. 9 in the d_ij form), xi = point i's position.
mat3 deformationGradient(int i, vec3 xi) {
  mat3 F = mat3(0.0);
  int end = int(texelFetch(neighbourOffset, i + 1).x);
  for (int e = int(texelFetch(neighbourOffset, i).x); e < end; ++e) {
    uvec4 pair = texelFetch(neighbours, e);
    F += mlsGradientTerm(xi, texelFetch(positions, int(pair.w)).xyz, uintBitsToFloat(pair.xyz));
  }
  return F;
}

#endif
