// Pass SHELL_FIT (docs/DESIGN.md section 3; only while the stabilisation is on and the body has shell
// points): one invocation per shell point r, after STRAIN and before STABILIZE. The GLSL twin of
// core::shellPredictions (src/sim/core/shell_penalty.h).
// in:  r's stencil (q, (y, W)), M_r, the stencil's u_q from STRAIN's (F, u) records.
// out: each entry's prediction z_e = B_e^T P_r as (z_e m, 0), which STABILIZE (and STABILIZE_ENERGY)
//      gather through a texture view of the same buffer (after a texture-fetch barrier).
#include "../common/layout.glsl"
#include "../common/shell_penalty.glsl"

layout(local_size_x = MFEM_COMPUTE_GROUP) in;

layout(std430, binding = MFEM_SSBO_SHELL_PREDICTION) writeonly buffer ShellPrediction { vec4 shellPrediction[]; };

uniform int count;  // #shell points

void main() {
  int r = int(gl_GlobalInvocationID.x);
  if (r >= count) return;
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
