// The shell penalty (src/sim/core/shell_penalty.h, the formulas and names), the GLSL twin of
// core::shellFit, core::shellForceCoefficients, core::shellEnergy and core::shellForce (the
// predictions themselves: shaders/sim/shell_fit.comp). Declares the samplers it reads (globals:
// STRAIN's (F, u) records, the shell data of src/sim/gpu/static_data.h, SHELL_FIT's predictions).
#ifndef MFEM_SHELL_PENALTY_GLSL
#define MFEM_SHELL_PENALTY_GLSL

#include "layout.glsl"

layout(binding = MFEM_UNIT_GRADIENT) uniform samplerBuffer gradients;  // STRAIN's (F_q column c, u_q[c])
layout(binding = MFEM_UNIT_SHELL_OFFSET) uniform usamplerBuffer shellOffset;            // #S + 1
layout(binding = MFEM_UNIT_SHELL_STENCIL_POINT) uniform usamplerBuffer shellStencilPoint;  // q per entry
layout(binding = MFEM_UNIT_SHELL_STENCIL) uniform samplerBuffer shellStencil;           // (y, W) per entry
layout(binding = MFEM_UNIT_SHELL_INVERSE) uniform samplerBuffer shellInverse;           // 60 texels per shell point
layout(binding = MFEM_UNIT_SHELL_PREDICTION) uniform samplerBuffer shellPredictions;    // (z_e, 0) per entry
layout(binding = MFEM_UNIT_SHELL_GATHER_OFFSET) uniform usamplerBuffer shellGatherOffset;  // #N + 1
layout(binding = MFEM_UNIT_SHELL_GATHER) uniform usamplerBuffer shellGather;            // (e, r) per entry

// Texels per shell point: A^-1 in 30 (row a in 3a .. 3a + 2, two zeros), then M = A^-1 + A^-1 R A^-1 in 30.
const int kShellInverseTexels = 60;

// B(y) = (1, y, y_x^2, y_y^2, y_z^2, y_x y_y, y_y y_z, y_z y_x).
void shellBasis(vec3 y, out float B[10]) {
  B[0] = 1.0;
  B[1] = y.x;
  B[2] = y.y;
  B[3] = y.z;
  B[4] = y.x * y.x;
  B[5] = y.y * y.y;
  B[6] = y.z * y.z;
  B[7] = y.x * y.y;
  B[8] = y.y * y.z;
  B[9] = y.z * y.x;
}

#ifdef MFEM_SHELL_FIT_IN_STRAIN
// u_q = x_q - X_q of the read set (point_response.glsl's displacement, included first): the fit runs
// inside STRAIN, whose records are being written; the same floats as the record's u.
vec3 shellDisplacement(int q) { return displacement(q); }
#else
// u_q = x_q - X_q from STRAIN's record (the w components of F's three columns).
vec3 shellDisplacement(int q) {
  return vec3(texelFetch(gradients, 3 * q).w, texelFetch(gradients, 3 * q + 1).w, texelFetch(gradients, 3 * q + 2).w);
}
#endif

// sum_e W_e B_e (u_q - u_i)^T over shell point r's stencil (ui: u of its point, the stencil's first entry).
void shellMoments(int r, vec3 ui, out vec3 b[10]) {
  for (int m = 0; m < 10; ++m) b[m] = vec3(0.0);
  int end = int(texelFetch(shellOffset, r + 1).x);
  for (int e = int(texelFetch(shellOffset, r).x); e < end; ++e) {
    vec4 yw = texelFetch(shellStencil, e);
    vec3 wu = yw.w * (shellDisplacement(int(texelFetch(shellStencilPoint, e).x)) - ui);
    float B[10];
    shellBasis(yw.xyz, B);
    for (int m = 0; m < 10; ++m) b[m] += B[m] * wu;
  }
}

// The product of r's matrix at texel offset `first` (0: A^-1, 30: M) with b (every index a constant
// once the 10-step loop is unrolled).
void shellTimes(int r, int first, vec3 b[10], out vec3 c[10]) {
  int base = kShellInverseTexels * r + first;
  for (int a = 0; a < 10; ++a) {
    vec4 r0 = texelFetch(shellInverse, base + 3 * a), r1 = texelFetch(shellInverse, base + 3 * a + 1),
         r2 = texelFetch(shellInverse, base + 3 * a + 2);
    c[a] = r0.x * b[0] + r0.y * b[1] + r0.z * b[2] + r0.w * b[3] + r1.x * b[4] + r1.y * b[5] + r1.z * b[6] +
           r1.w * b[7] + r2.x * b[8] + r2.y * b[9];
  }
}

// c_r = A_r^-1 b_r, the fit of u - u_i.
void shellFit(int r, vec3 ui, out vec3 c[10]) {
  vec3 b[10];
  shellMoments(r, ui, b);
  shellTimes(r, 0, b, c);
}

// 1/2 sum_e W_e |u_q - u_i - B_e^T c_r|^2 (core::shellEnergy without k), m^3.
float shellEnergy(int r) {
  int begin = int(texelFetch(shellOffset, r).x), end = int(texelFetch(shellOffset, r + 1).x);
  vec3 ui = shellDisplacement(int(texelFetch(shellStencilPoint, begin).x));
  vec3 c[10];
  shellFit(r, ui, c);
  float sum = 0.0;
  for (int e = begin; e < end; ++e) {
    vec4 yw = texelFetch(shellStencil, e);
    vec3 residual = shellDisplacement(int(texelFetch(shellStencilPoint, e).x)) - ui;
    float B[10];
    shellBasis(yw.xyz, B);
    for (int m = 0; m < 10; ++m) residual -= B[m] * c[m];
    sum += yw.w * dot(residual, residual);
  }
  return 0.5 * sum;
}

// P_r = M_r b_r + u_i e_0 (= c_r + A_r^-1 R_r c_r + u_i e_0, core::shellForceCoefficients), 30 floats.
void shellForceCoefficients(int r, out float P[30]) {
  vec3 ui = shellDisplacement(int(texelFetch(shellStencilPoint, int(texelFetch(shellOffset, r).x)).x));
  vec3 b[10], p[10];
  shellMoments(r, ui, b);
  shellTimes(r, 30, b, p);
  p[0] += ui;
  for (int a = 0; a < 10; ++a) {
    P[3 * a] = p[a].x;
    P[3 * a + 1] = p[a].y;
    P[3 * a + 2] = p[a].z;
  }
}

// sum over point q's gather list of W_e (u_q - z_e): core::shellForce is -k times it, N / Pa.
vec3 shellForceSum(int q, vec3 uq) {
  vec3 sum = vec3(0.0);
  int end = int(texelFetch(shellGatherOffset, q + 1).x);
  for (int g = int(texelFetch(shellGatherOffset, q).x); g < end; ++g) {
    int e = int(texelFetch(shellGather, g).x);
    sum += texelFetch(shellStencil, e).w * (uq - texelFetch(shellPredictions, e).xyz);
  }
  return sum;
}

#ifdef MFEM_SHELL_PREDICTION_WRITER
layout(std430, binding = MFEM_SSBO_SHELL_PREDICTION) writeonly buffer ShellPrediction { vec4 shellPrediction[]; };

// Shell point r's fit, then each stencil entry's prediction z_e = B_e^T P_r as (z_e m, 0)
// (core::shellPredictions): pass SHELL_FIT, or STRAIN when the fit runs there.
void writeShellPredictions(int r) {
  float P[30];
  shellForceCoefficients(r, P);
  int end = int(texelFetch(shellOffset, r + 1).x);
  for (int e = int(texelFetch(shellOffset, r).x); e < end; ++e) {
    float B[10];
    shellBasis(texelFetch(shellStencil, e).xyz, B);
    vec3 z = vec3(0.0);
    for (int m = 0; m < 10; ++m) z += B[m] * vec3(P[3 * m], P[3 * m + 1], P[3 * m + 2]);
    shellPrediction[e] = vec4(z, 0.0);
  }
}
#endif

// The shell point r whose own stencil (first entry) is q, from q's gather list; -1 when q is none.
int shellPointOf(int q) {
  int end = int(texelFetch(shellGatherOffset, q + 1).x);
  for (int g = int(texelFetch(shellGatherOffset, q).x); g < end; ++g) {
    uvec2 er = texelFetch(shellGather, g).xy;
    if (int(texelFetch(shellOffset, int(er.y)).x) == int(er.x)) return int(er.y);
  }
  return -1;
}

#endif
