// What the user holds while dragging: vertex 0 = the grabbed vertex of the drawn mesh (record.shown,
// at its current position), vertex 1 = the drag target (the mouse ray at the grab depth), both read
// on the GPU from the solver's pick record (shaders/common/pick_record.glsl), so nothing comes back
// to the CPU. Drawn as GL_LINES (the pull) and GL_POINTS (both ends).
#include "render_layout.glsl"
#include "../common/pick_record.glsl"
layout(binding = MFEM_RENDER_UNIT_PICK) uniform usamplerBuffer pickRecord;
uniform mat4 view;
uniform mat4 projection;
uniform vec3 rayOrigin;     // world, m
uniform vec3 rayDirection;  // unit length
uniform float pointSize;    // pixels
flat out int end;           // 0 grabbed point, 1 target

void main() {
  const PickRecord record = fetchPickRecord(pickRecord);
  end = gl_VertexID & 1;
  gl_PointSize = pointSize;
  if (record.found == 0u) {  // nothing grabbed: outside the clip volume
    gl_Position = vec4(2.0, 2.0, 2.0, 1.0);
    return;
  }
  const vec3 world = end == 0 ? texelFetch(position, int(record.shown)).xyz : rayOrigin + rayDirection * record.depth;
  gl_Position = projection * (view * vec4(world, 1.0));
}
