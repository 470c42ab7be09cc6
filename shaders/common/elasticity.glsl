// Point-based elasticity of Müller et al. 2004, the float twins of src/sim/cpu/elasticity.h:
// same names, same argument order, same formulas, so the two files can be diffed side by side.
// F maps rest offsets to deformed offsets; E, S in the rest frame; stresses in Pa.
// The sum over the neighbours (deformationGradient) reads the neighbour buffers, so it lives in
// point_response.glsl with the samplers; pointResponse here is the one caller of the stress chain.
#ifndef MFEM_ELASTICITY_GLSL
#define MFEM_ELASTICITY_GLSL

// One pair's term of the MLS gradient: (x_j - x_i) d_ij^T (Eq. 9 in the d_ij form of docs/DESIGN.md).
mat3 mlsGradientTerm(vec3 xi, vec3 xj, vec3 dij) { return outerProduct(xj - xi, dij); }

// Green-St Venant strain E = 1/2 (F^T F - I), Eq. 2 with the textbook 1/2.
mat3 greenStrain(mat3 F) { return 0.5 * (transpose(F) * F - mat3(1.0)); }

// St Venant-Kirchhoff S = lambda tr(E) I + 2 mu E (Eq. 3 with Lamé parameters), Pa.
mat3 hookeStress(mat3 E, float lambda, float mu) {
  float trace = E[0][0] + E[1][1] + E[2][2];
  return lambda * trace * mat3(1.0) + 2.0 * mu * E;
}

// Cofactor of F, columns (c1 x c2, c2 x c0, c0 x c1); equals det(F) F^-T (Eq. 12's derivative).
mat3 cofactor(mat3 F) { return mat3(cross(F[1], F[2]), cross(F[2], F[0]), cross(F[0], F[1])); }

// G_i = -V_i F S - kv V_i (det F - 1) cof(F) (Eqs. 10-14); G_i d_ij is the force on neighbour j, N.
mat3 forceMatrix(mat3 F, mat3 S, float volume, float kv) {
  return -volume * (F * S) - kv * volume * (determinant(F) - 1.0) * cofactor(F);
}

// mu E:E + lambda/2 tr(E)^2 + kv/2 (det F - 1)^2, J/m^3 (Eqs. 4, 11).
float strainEnergyDensity(mat3 F, mat3 E, float lambda, float mu, float kv) {
  float ee = dot(E[0], E[0]) + dot(E[1], E[1]) + dot(E[2], E[2]);
  float trace = E[0][0] + E[1][1] + E[2][2];
  float dv = determinant(F) - 1.0;
  return mu * ee + 0.5 * lambda * trace * trace + 0.5 * kv * dv * dv;
}

// Von Mises equivalent sqrt(3/2 s:s) of a symmetric stress, s its deviator, Pa.
float vonMises(mat3 stress) {
  float mean = (stress[0][0] + stress[1][1] + stress[2][2]) / 3.0;
  mat3 dev = stress - mean * mat3(1.0);
  return sqrt(1.5 * (dot(dev[0], dev[0]) + dot(dev[1], dev[1]) + dot(dev[2], dev[2])));
}

// sqrt(1 + max_i |sigma_i^2 - 1|) over F's singular values (equivalentStretch in elasticity.h): the
// largest principal stretch, or the compression's equivalent when that is larger; 1 for a rotation.
float equivalentStretch(mat3 F) {
  mat3 C = transpose(F) * F;
  float q = (C[0][0] + C[1][1] + C[2][2]) / 3.0;
  float offDiagonal = C[1][0] * C[1][0] + C[2][0] * C[2][0] + C[2][1] * C[2][1];
  float p2 = (C[0][0] - q) * (C[0][0] - q) + (C[1][1] - q) * (C[1][1] - q) + (C[2][2] - q) * (C[2][2] - q) +
             2.0 * offDiagonal;
  float largest = q, smallest = q;
  if (p2 > 0.0) {
    float p = sqrt(p2 / 6.0);
    float r = clamp(determinant((C - q * mat3(1.0)) / p) / 2.0, -1.0, 1.0);
    float phi = acos(r) / 3.0;
    largest = q + 2.0 * p * cos(phi);
    smallest = q + 2.0 * p * cos(phi + 2.0943951);
  }
  return sqrt(1.0 + max(abs(largest - 1.0), abs(smallest - 1.0)));
}

// Everything one point's F gives, computed once (PointResponse in elasticity.h).
struct PointResponse {
  mat3 F;
  mat3 stress;       // second Piola-Kirchhoff S, Pa
  mat3 forceMatrix;  // G_i, N m
  float energyDensity;  // J/m^3 incl. kv
  float vonMises;       // of S, Pa
  float detF;
  float stretch;        // equivalentStretch(F)
};

PointResponse pointResponse(mat3 F, float volume, float lambda, float mu, float kv) {
  PointResponse r;
  r.F = F;
  mat3 E = greenStrain(F);
  r.stress = hookeStress(E, lambda, mu);
  r.forceMatrix = forceMatrix(F, r.stress, volume, kv);
  r.energyDensity = strainEnergyDensity(F, E, lambda, mu, kv);
  r.vonMises = vonMises(r.stress);
  r.detF = determinant(F);
  r.stretch = equivalentStretch(F);
  return r;
}

#endif
