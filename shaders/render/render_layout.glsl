// Texture units and the scalar normalisation shared by the render passes
// (constants mirrored in src/render/renderer_gpu.h, namespace unit).
layout(binding = 0) uniform samplerBuffer position;  // #V vec4: xyz world, w ignored
layout(binding = 1) uniform samplerBuffer scalar;    // floats, raw: vertex v's at v * stride + offset
layout(binding = 2) uniform usamplerBuffer tets;     // #T uvec4 vertex indices

uniform vec2 scalarRange;  // (min, 1 / (max - min)): raw scalar -> [0, 1]
uniform ivec2 scalarLayout = ivec2(1, 0);  // (stride, offset) in floats of the scalar texture

float normalisedScalar(uint v) {
  float raw = texelFetch(scalar, int(v) * scalarLayout.x + scalarLayout.y).r;
  return clamp((raw - scalarRange.x) * scalarRange.y, 0.0, 1.0);
}
