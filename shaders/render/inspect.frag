// MFEM_SHADE_SURFACE: flat-shaded boundary faces (headlight, two-sided), coloured by the
// transfer function; MFEM_SURFACE_OVERLAY: the same shading of the uniform colour, premultiplied by
// its alpha (Mode::VolumeSurface). MFEM_FLAT_COLOUR: constant colour (wireframe). MFEM_POINT_SPRITES: round
// points coloured by the transfer function.
#include "render_units.glsl"
in vec3 eye;
in float value;
layout(binding = MFEM_RENDER_UNIT_TRANSFER) uniform sampler1D transfer;
uniform vec4 colour;
out vec4 fragColour;

vec3 transferColour(float s) {
  const float n = float(textureSize(transfer, 0));
  return texture(transfer, (s * (n - 1.0) + 0.5) / n).rgb;
}

void main() {
#if defined(MFEM_SHADE_SURFACE) || defined(MFEM_SURFACE_OVERLAY)
  const vec3 normal = normalize(cross(dFdx(eye), dFdy(eye)));
  const float light = 0.25 + 0.75 * abs(dot(normal, normalize(-eye)));
#ifdef MFEM_SURFACE_OVERLAY
  fragColour = vec4(colour.rgb * (light * colour.a), colour.a);  // premultiplied
#else
  fragColour = vec4(transferColour(value) * light, 1.0);
#endif
#elif defined(MFEM_POINT_SPRITES)
  if (length(gl_PointCoord - vec2(0.5)) > 0.5) discard;
  fragColour = vec4(mix(transferColour(value), vec3(1.0), 0.3), 1.0);
#else
  fragColour = colour;
#endif
}
