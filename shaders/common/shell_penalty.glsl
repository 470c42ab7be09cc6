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
layout(binding = MFEM_UNIT_SHELL_INVERSE) uniform samplerBuffer shellInverse;           // 26 texels per shell point
layout(binding = MFEM_UNIT_SHELL_PREDICTION) uniform samplerBuffer shellPredictions;    // (z_e, 0) per entry
layout(binding = MFEM_UNIT_SHELL_GATHER_OFFSET) uniform usamplerBuffer shellGatherOffset;  // #N + 1
layout(binding = MFEM_UNIT_SHELL_GATHER) uniform usamplerBuffer shellGather;            // (e, r) per entry

// Texels per shell point: A^-1 row-major in 25, then (rho, 0, 0, 0).
const int kShellInverseTexels = 26;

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

// u_q = x_q - X_q from STRAIN's record (the w components of F's three columns).
vec3 shellDisplacement(int q) {
  return vec3(texelFetch(gradients, 3 * q).w, texelFetch(gradients, 3 * q + 1).w, texelFetch(gradients, 3 * q + 2).w);
}

// c_r, the fit of u - u_i over shell point r's stencil (ui: u of its point, the stencil's first entry).
void shellFit(int r, vec3 ui, out vec3 c[10]) {
  vec3 b[10];
  for (int m = 0; m < 10; ++m) b[m] = vec3(0.0);
  int end = int(texelFetch(shellOffset, r + 1).x);
  for (int e = int(texelFetch(shellOffset, r).x); e < end; ++e) {
    vec4 yw = texelFetch(shellStencil, e);
    vec3 wu = yw.w * (shellDisplacement(int(texelFetch(shellStencilPoint, e).x)) - ui);
    float B[10];
    shellBasis(yw.xyz, B);
    for (int m = 0; m < 10; ++m) b[m] += B[m] * wu;
  }
  for (int a = 0; a < 10; ++a) c[a] = vec3(0.0);
  for (int t = 0; t < 25; ++t) {
    vec4 rows = texelFetch(shellInverse, kShellInverseTexels * r + t);
    for (int k = 0; k < 4; ++k) c[(4 * t + k) / 10] += rows[k] * b[(4 * t + k) % 10];
  }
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

// P_r = c_r + A_r^-1 R_r c_r + u_i e_0 (core::shellForceCoefficients), 30 floats.
void shellForceCoefficients(int r, out float P[30]) {
  vec3 ui = shellDisplacement(int(texelFetch(shellStencilPoint, int(texelFetch(shellOffset, r).x)).x));
  vec3 c[10];
  shellFit(r, ui, c);
  float rho = texelFetch(shellInverse, kShellInverseTexels * r + 25).x;
  vec3 p[10];
  for (int a = 0; a < 10; ++a) p[a] = c[a];
  for (int t = 1; t < 25; ++t) {  // row a's quadratic columns m = 4 .. 9 start in texel 1
    vec4 rows = texelFetch(shellInverse, kShellInverseTexels * r + t);
    for (int k = 0; k < 4; ++k) {
      int m = (4 * t + k) % 10;
      if (m >= 4) p[(4 * t + k) / 10] += rows[k] * rho * c[m];
    }
  }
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
