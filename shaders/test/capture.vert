// Trivial transform-feedback program for the harness test: out = in * scale + vertex id.
#include "capture_common.glsl"
layout(location = 0) in vec4 value;
uniform float scale;
out vec4 captured;
void main() { captured = transformValue(value, scale, gl_VertexID); }
