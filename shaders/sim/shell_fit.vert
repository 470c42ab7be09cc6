// Pass SHELL_FIT (docs/DESIGN.md section 3; only while the stabilisation is on and the body has shell
// points): one vertex per shell point r, rasterizer discarded, after STRAIN and before STABILIZE.
// The GLSL twin of core::shellForceCoefficients (src/sim/core/shell_penalty.h).
// in:  r's stencil (q, (y, W)), A_r^-1 and rho_r, the stencil's u_q from STRAIN's (F, u) records.
// out: P_r's 30 floats in p0 .. p7 (captured interleaved, 128 bytes per shell point, the last two
//      floats 0), which STABILIZE (and STABILIZE_ENERGY) gather.
#include "../common/shell_penalty.glsl"

out vec4 p0;
out vec4 p1;
out vec4 p2;
out vec4 p3;
out vec4 p4;
out vec4 p5;
out vec4 p6;
out vec4 p7;

void main() {
  float P[30];
  shellForceCoefficients(gl_VertexID, P);
  p0 = vec4(P[0], P[1], P[2], P[3]);
  p1 = vec4(P[4], P[5], P[6], P[7]);
  p2 = vec4(P[8], P[9], P[10], P[11]);
  p3 = vec4(P[12], P[13], P[14], P[15]);
  p4 = vec4(P[16], P[17], P[18], P[19]);
  p5 = vec4(P[20], P[21], P[22], P[23]);
  p6 = vec4(P[24], P[25], P[26], P[27]);
  p7 = vec4(P[28], P[29], 0.0, 0.0);
}
