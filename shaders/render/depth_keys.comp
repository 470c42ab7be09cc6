// Per tet: sort key of its deformed centroid in eye space, ascending = farthest first.
// Orthographic: eye z; perspective: -|corners| (distance to the eye), both negative in front.
#include "render_layout.glsl"
layout(local_size_x = 256) in;
layout(std430, binding = MFEM_RENDER_SSBO_KEYS) writeonly buffer Keys { uint keys[]; };
uniform mat4 view;
uniform uint tetCount;
uniform int perspective;

void main() {
  const uint t = gl_GlobalInvocationID.x;
  if (t >= tetCount) return;
  const uvec4 v = texelFetch(tets, int(t));
  vec3 corners = vec3(0.0);
  for (int i = 0; i < 4; ++i) corners += texelFetch(position, int(v[i])).xyz;
  const vec3 eye = (view * vec4(0.25 * corners, 1.0)).xyz;
  keys[t] = orderedBits(perspective != 0 ? -length(eye) : eye.z);
}
