// Pass SHELL_FIT (docs/DESIGN.md section 3; only while the stabilisation is on and the body has shell
// points): one invocation per shell point r, after STRAIN and before STABILIZE. The GLSL twin of
// core::shellPredictions (src/sim/core/shell_penalty.h).
// in:  r's stencil (q, (y, W)), M_r, the stencil's u_q from STRAIN's (F, u) records.
// out: each entry's prediction z_e = B_e^T P_r as (z_e m, 0), which STABILIZE (and STABILIZE_ENERGY)
//      gather through a texture view of the same buffer (after a texture-fetch barrier). A body with
//      few shell points runs the same fit inside STRAIN instead (strain.vert, MFEM_SHELL_FIT_IN_STRAIN).
#define MFEM_SHELL_PREDICTION_WRITER
#include "../common/layout.glsl"
#include "../common/shell_penalty.glsl"

layout(local_size_x = MFEM_COMPUTE_GROUP) in;

uniform int count;  // #shell points

void main() {
  int r = int(gl_GlobalInvocationID.x);
  if (r < count) writeShellPredictions(r);
}
