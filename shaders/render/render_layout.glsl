// Texture units and the scalar normalisation shared by the render passes
// (constants mirrored in src/render/renderer_gpu.h, namespace unit).
layout(binding = 0) uniform samplerBuffer position;  // #V vec4: xyz world, w ignored
layout(binding = 1) uniform samplerBuffer scalar;    // #V float, raw
layout(binding = 2) uniform usamplerBuffer tets;     // #T uvec4 vertex indices

uniform vec2 scalarRange;  // (min, 1 / (max - min)): raw scalar -> [0, 1]

float normalisedScalar(uint v) {
  return clamp((texelFetch(scalar, int(v)).r - scalarRange.x) * scalarRange.y, 0.0, 1.0);
}
