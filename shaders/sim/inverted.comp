// The folded-mesh meter (mesh::invertedTets is the CPU twin): one invocation per render tet t counts
// det[x_b - x_a, x_c - x_a, x_d - x_a] < 0 into the status block's `inverted` (atomicAdd), with the
// watchdog's check of the same state (sim/gpu/watchdog.h). The caller clears the block.
#include "../common/layout.glsl"
#include "../common/status_block.glsl"

layout(local_size_x = MFEM_COMPUTE_GROUP) in;

layout(binding = MFEM_UNIT_POSITION) uniform samplerBuffer positions;
layout(binding = MFEM_UNIT_TET_CORNERS) uniform usamplerBuffer tetCorners;

uniform int tetCount;

void main() {
  int t = int(gl_GlobalInvocationID.x);
  if (t >= tetCount) return;
  uvec4 c = texelFetch(tetCorners, t);
  vec3 a = texelFetch(positions, int(c.x)).xyz;
  if (determinant(mat3(texelFetch(positions, int(c.y)).xyz - a, texelFetch(positions, int(c.z)).xyz - a,
                       texelFetch(positions, int(c.w)).xyz - a)) < 0.0)
    atomicAdd(inverted, 1u);
}
