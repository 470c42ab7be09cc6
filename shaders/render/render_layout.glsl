// The vertex inputs and the scalar normalisation shared by the render passes (units in
// render_units.glsl).
#include "render_units.glsl"
layout(binding = MFEM_RENDER_UNIT_POSITION) uniform samplerBuffer position;  // #V vec4: xyz world, w ignored
layout(binding = MFEM_RENDER_UNIT_SCALAR) uniform samplerBuffer scalar;      // raw: v's at v * stride + offset
layout(binding = MFEM_RENDER_UNIT_TETS) uniform usamplerBuffer tets;         // #T uvec4 vertex indices
layout(binding = MFEM_RENDER_UNIT_DISTANCE) uniform samplerBuffer distanceToSurface;  // #V, normalised

uniform vec2 scalarRange;  // (min, 1 / (max - min)): raw scalar -> [0, 1]
uniform ivec2 scalarLayout = ivec2(1, 0);  // (stride, offset) in floats of the scalar texture
// autoRange = 1: scalarRange is ignored and the scalar maps [min(0, low), high] of this frame's GPU
// reduction (scalar_range.comp) to [0, 1].
uniform int autoRange = 0;
layout(std140, binding = MFEM_RENDER_UBO_RANGE) uniform ScalarRange { uvec4 rangeBits; };

// Float -> uint with the same order (negative floats reversed, positives above them), and back.
uint orderedBits(float x) {
  const uint b = floatBitsToUint(x);
  return (b & 0x80000000u) != 0u ? ~b : b | 0x80000000u;
}
float fromOrderedBits(uint b) { return uintBitsToFloat((b & 0x80000000u) != 0u ? b & 0x7fffffffu : ~b); }

vec2 effectiveRange() {
  if (autoRange == 0) return scalarRange;
  if (rangeBits.x > rangeBits.y) return vec2(0.0);  // no finite value found: everything maps to 0
  const float low = min(0.0, fromOrderedBits(rangeBits.x)), high = fromOrderedBits(rangeBits.y);
  return vec2(low, high > low ? 1.0 / (high - low) : 0.0);
}

float normalisedScalar(uint v) {
  float raw = texelFetch(scalar, int(v) * scalarLayout.x + scalarLayout.y).r;
  if (isnan(raw) || isinf(raw)) return 0.0;  // (GLSL leaves clamp of NaN undefined)
  const vec2 range = effectiveRange();
  return clamp((raw - range.x) * range.y, 0.0, 1.0);
}
