// One sample point's response to the read set's positions, the GLSL twin of
// src/sim/core/point_response.h: deformationGradient from the forward neighbour lists, then
// elasticity.glsl's pointResponse. Declares the samplers it reads (globals, so every pass that
// includes it reads the same units): the read set's positions, the rest positions and the forward CSR.
#ifndef MFEM_POINT_RESPONSE_GLSL
#define MFEM_POINT_RESPONSE_GLSL

#include "layout.glsl"
#include "elasticity.glsl"

layout(binding = MFEM_UNIT_POSITION) uniform samplerBuffer positions;              // x_j, world m
layout(binding = MFEM_UNIT_NEIGHBOURS) uniform usamplerBuffer neighbours;          // (bits of d_ij, j)
layout(binding = MFEM_UNIT_NEIGHBOUR_OFFSET) uniform usamplerBuffer neighbourOffset;  // #N + 1
layout(binding = MFEM_UNIT_REST_POSITION_MASS) uniform samplerBuffer restPositionMass;  // (X_j, m_j)

// u_j = x_j - X_j of the read set, world m.
vec3 displacement(int j) { return texelFetch(positions, j).xyz - texelFetch(restPositionMass, j).xyz; }

// F_i = I + sum_{j in N(i)} (u_j - u_i) d_ij^T (Eqs. 8-9 in the d_ij form; point_response.h says why
// displacements), xi = point i's position.
mat3 deformationGradient(int i, vec3 xi) {
  vec3 ui = xi - texelFetch(restPositionMass, i).xyz;
  mat3 F = mat3(1.0);
  int end = int(texelFetch(neighbourOffset, i + 1).x);
  for (int e = int(texelFetch(neighbourOffset, i).x); e < end; ++e) {
    uvec4 pair = texelFetch(neighbours, e);
    F += mlsGradientTerm(ui, displacement(int(pair.w)), uintBitsToFloat(pair.xyz));
  }
  return F;
}

#endif
