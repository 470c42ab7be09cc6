// Grab marker colours: round dots (points) with a dark rim, the pull line between them.
flat in int end;
uniform vec4 grabbedColour;
uniform vec4 targetColour;
uniform int drawingPoints;  // 1: GL_POINTS (round sprites), 0: the line
out vec4 colour;

void main() {
  const vec4 c = end == 0 ? grabbedColour : targetColour;
  if (drawingPoints == 0) {
    colour = vec4(c.rgb, 0.8);
    return;
  }
  const float r = length(gl_PointCoord - vec2(0.5)) * 2.0;  // 0 centre, 1 rim
  if (r > 1.0) discard;
  colour = r > 0.7 ? vec4(0.05, 0.05, 0.05, 1.0) : c;
}
