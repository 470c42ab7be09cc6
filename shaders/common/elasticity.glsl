// Point-based elasticity of Müller et al. 2004, the float twins of src/sim/core/elasticity.h:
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

// G_i = -V_i P - kv V_i (det F - 1) cof(F), P the model's first Piola stress (Eqs. 10-14); G_i d_ij is
// the force on neighbour j, N.
mat3 forceMatrix(mat3 F, mat3 P, float volume, float kv) {
  return -volume * P - kv * volume * (determinant(F) - 1.0) * cofactor(F);
}

// StVK mu E:E + lambda/2 tr(E)^2, J/m^3 (Eq. 4).
float stvkEnergyDensity(mat3 E, float lambda, float mu) {
  float ee = dot(E[0], E[0]) + dot(E[1], E[1]) + dot(E[2], E[2]);
  float trace = E[0][0] + E[1][1] + E[2][2];
  return mu * ee + 0.5 * lambda * trace * trace;
}

// kv/2 (det F - 1)^2, J/m^3 (Eq. 11), added to every model's.
float volumeEnergyDensity(mat3 F, float kv) {
  float dv = determinant(F) - 1.0;
  return 0.5 * kv * dv * dv;
}

// Stable neo-Hookean (Smith, de Goes, Kim 2018, without the log term), mu_n = mu, lam = lambda + mu,
// alpha = 1 + mu / lam: P = mu F + lam (J - alpha) cof(F), Pa.
mat3 neoHookeanStress(mat3 F, float lambda, float mu) {
  float lam = lambda + mu, alpha = 1.0 + mu / lam;
  return mu * F + lam * (determinant(F) - alpha) * cofactor(F);
}

// mu/2 (I_C - 3) - mu (J - 1) + lam/2 (J - 1)^2 (0 at rest), J/m^3.
float neoHookeanEnergyDensity(mat3 F, float lambda, float mu) {
  float lam = lambda + mu, dj = determinant(F) - 1.0;
  float ic = dot(F[0], F[0]) + dot(F[1], F[1]) + dot(F[2], F[2]);
  return 0.5 * mu * (ic - 3.0) - mu * dj + 0.5 * lam * dj * dj;
}

// Proper rotation maximising tr(R^T F) (polarRotation in elasticity.h: Horn's quaternion as the
// dominant eigenvector of the shifted 4x4 N(F), by at most kRotationSquarings normalised squarings).
const int kRotationSquarings = 8;
const float kRotationRankOne = 1e-4;  // float: (5e-5)^2 ~ 2.5e-9; the C++ twin stops at 1e-8
mat3 polarRotation(mat3 F) {
  float trace = F[0][0] + F[1][1] + F[2][2];
  vec3 z = vec3(F[1][2] - F[2][1], F[2][0] - F[0][2], F[0][1] - F[1][0]);
  float c = sqrt((dot(F[0], F[0]) + dot(F[1], F[1]) + dot(F[2], F[2])) / 3.0);
  if (!(c > 0.0)) return mat3(1.0);
  mat4 N = mat4(0.0);
  for (int col = 0; col < 3; ++col) {
    for (int row = 0; row < 3; ++row) N[col][row] = F[col][row] + F[row][col];
    N[col][col] += c - trace;
    N[col][3] = z[col];
    N[3][col] = z[col];
  }
  N[3][3] = trace + c;
  mat4 M = N;
  for (int k = 0; k < kRotationSquarings; ++k) {
    M = M * M;
    float t = M[0][0] + M[1][1] + M[2][2] + M[3][3];
    M /= t;
    if (k > 0 && t > 1.0 - kRotationRankOne) break;  // rank one to float precision
  }
  int best = 0;
  for (int col = 1; col < 4; ++col)
    if (dot(M[col], M[col]) > dot(M[best], M[best])) best = col;
  vec4 q = normalize(N * M[best]);
  vec3 v = q.xyz;
  float w = q.w;
  mat3 K = mat3(vec3(0.0, v.z, -v.y), vec3(-v.z, 0.0, v.x), vec3(v.y, -v.x, 0.0));
  return (w * w - dot(v, v)) * mat3(1.0) + 2.0 * outerProduct(v, v) + 2.0 * w * K;
}

// Fixed corotated (Stomakhin et al. 2012): P = 2 mu (F - R) + lambda (J - 1) cof(F), Pa.
mat3 corotatedStress(mat3 F, mat3 R, float lambda, float mu) {
  return 2.0 * mu * (F - R) + lambda * (determinant(F) - 1.0) * cofactor(F);
}

// mu |F - R|^2 + lambda/2 (J - 1)^2, J/m^3.
float corotatedEnergyDensity(mat3 F, mat3 R, float lambda, float mu) {
  mat3 D = F - R;
  float dj = determinant(F) - 1.0;
  return mu * (dot(D[0], D[0]) + dot(D[1], D[1]) + dot(D[2], D[2])) + 0.5 * lambda * dj * dj;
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

// The models' GLSL ids, glslId() of the table (src/sim/core/material_model.h), as the passes'
// MFEM_MATERIAL_MODEL define and the clock's model uniform take them; ShaderTable.GlslModelIdsMatch
// checks each kModel<Key> against the row of that key.
const int kModelStVK = 0, kModelNeoHookean = 1, kModelCorotated = 2;

// T(s) / T(1), the model's bound on its elastic tangent at stretch s = sqrt(1 + e), e > 0: the
// float twin of MaterialModelInfo::elasticStiffening (core/material_model.cpp has the derivations).
float modelStiffening(int model, float lambda, float mu, float e) {
  float s = sqrt(1.0 + e), s4 = (1.0 + e) * (1.0 + e);
  float jMax = s * s * s, jMin = pow(max(0.0, 1.0 - e), 1.5);
  if (model == kModelNeoHookean) {
    float lam = lambda + mu, alpha = 1.0 + mu / lam;
    float jTerm = max(abs(jMax - alpha), abs(alpha - jMin));
    return (mu + lam * s4 + lam * s * jTerm) / (lambda + 3.0 * mu);
  }
  if (model == kModelCorotated) {
    float jTerm = max(jMax - 1.0, 1.0 - jMin);
    return (2.0 * mu + lambda * s4 + lambda * s * jTerm) / (lambda + 2.0 * mu);
  }
  return 1.0 + 2.5 * e;
}

// sim::stretchStiffening (core/step_policy.cpp): the bound on the tangent modulus at stretch s over
// the rest P-wave modulus, in float. STRAIN and the watchdog apply it per point (core/stiffness_rows.h).
float stretchStiffening(int model, float lambda, float mu, float kv, float stretch) {
  const float kRoundingSlack = 1e-6;  // F of the rest state is I up to the float MLS sum's rounding
  if (!(stretch > 1.0 + kRoundingSlack)) return 1.0;
  float e = stretch * stretch - 1.0;  // max_i |sigma_i^2 - 1|
  float elastic = lambda + 2.0 * mu;
  float volumeChange = max(pow(1.0 + e, 1.5) - 1.0, 1.0 - pow(max(0.0, 1.0 - e), 1.5));
  float volume = (1.0 + e) * (1.0 + e) + sqrt(1.0 + e) * volumeChange;
  return (elastic * modelStiffening(model, lambda, mu, e) + kv * volume) / (elastic + kv);
}

// Everything one point's F gives, computed once (PointResponse in elasticity.h).
struct PointResponse {
  mat3 F;
  mat3 stress;       // StVK: second Piola-Kirchhoff S; the others: Kirchhoff tau = P F^T, Pa
  mat3 forceMatrix;  // G_i, N m
  float energyDensity;  // J/m^3 incl. kv
  float vonMises;       // of stress, Pa
  float detF;
  float stretch;        // equivalentStretch(F)
};

// model: a compile-time constant in every pass (MFEM_MATERIAL_MODEL), so the switch folds away.
PointResponse pointResponse(mat3 F, float volume, int model, float lambda, float mu, float kv) {
  PointResponse r;
  r.F = F;
  mat3 P;
  if (model == kModelNeoHookean) {
    P = neoHookeanStress(F, lambda, mu);
    r.stress = P * transpose(F);
    r.energyDensity = neoHookeanEnergyDensity(F, lambda, mu);
  } else if (model == kModelCorotated) {
    mat3 R = polarRotation(F);
    P = corotatedStress(F, R, lambda, mu);
    r.stress = P * transpose(F);
    r.energyDensity = corotatedEnergyDensity(F, R, lambda, mu);
  } else {
    mat3 E = greenStrain(F);
    r.stress = hookeStress(E, lambda, mu);
    P = F * r.stress;
    r.energyDensity = stvkEnergyDensity(E, lambda, mu);
  }
  r.forceMatrix = forceMatrix(F, P, volume, kv);
  r.energyDensity += volumeEnergyDensity(F, kv);
  r.vonMises = vonMises(r.stress);
  r.detF = determinant(F);
  r.stretch = equivalentStretch(F);
  return r;
}

#endif
