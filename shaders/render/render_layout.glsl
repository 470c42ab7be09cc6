// The vertex inputs and the scalar normalisation shared by the render passes (units in
// render_units.glsl).
#include "render_units.glsl"
layout(binding = MFEM_RENDER_UNIT_POSITION) uniform samplerBuffer position;  // #V vec4: xyz world, w ignored
layout(binding = MFEM_RENDER_UNIT_SCALAR) uniform samplerBuffer scalar;      // raw: v's at v * stride + offset
layout(binding = MFEM_RENDER_UNIT_TETS) uniform usamplerBuffer tets;         // #T uvec4 vertex indices
layout(binding = MFEM_RENDER_UNIT_DISTANCE) uniform samplerBuffer distanceToSurface;  // #V, normalised

uniform vec2 scalarRange;  // (min, 1 / (max - min)): raw scalar -> [0, 1]
uniform ivec2 scalarLayout = ivec2(1, 0);  // (stride, offset) in floats of the scalar texture

float normalisedScalar(uint v) {
  float raw = texelFetch(scalar, int(v) * scalarLayout.x + scalarLayout.y).r;
  return clamp((raw - scalarRange.x) * scalarRange.y, 0.0, 1.0);
}
