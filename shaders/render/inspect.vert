// Inspection modes (surface, wireframe, points): the vertex index (gl_VertexID, the element index
// under glDrawElements) fetches the current position from the position texture buffer.
#include "render_layout.glsl"
uniform mat4 view;
uniform mat4 projection;
uniform float pointSize;
out vec3 eye;
out float value;

void main() {
  eye = (view * vec4(texelFetch(position, gl_VertexID).xyz, 1.0)).xyz;
  value = normalisedScalar(uint(gl_VertexID));
  gl_Position = projection * vec4(eye, 1.0);
  gl_PointSize = pointSize;
}
