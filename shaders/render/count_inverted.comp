// The folded-mesh meter on the rendered mesh of a resampled scene (src/app/mapped_simulation.h;
// shaders/sim/inverted.comp counts the simulation tets): one invocation per rendered tet counts
// det[x_b - x_a, x_c - x_a, x_d - x_a] < 0 of the mapped positions into `inverted` (the caller clears it).
layout(local_size_x = 256) in;

layout(std430, binding = 0) readonly buffer RenderPositions { vec4 renderPosition[]; };
layout(std430, binding = 1) readonly buffer RenderTets { uvec4 renderTet[]; };
layout(std430, binding = 2) buffer Counter { uint inverted; };

uniform uint tetCount;

void main() {
  uint t = gl_GlobalInvocationID.x;
  if (t >= tetCount) return;
  uvec4 c = renderTet[t];
  vec3 a = renderPosition[c.x].xyz;
  if (determinant(mat3(renderPosition[c.y].xyz - a, renderPosition[c.z].xyz - a, renderPosition[c.w].xyz - a)) < 0.0)
    atomicAdd(inverted, 1u);
}
