// HAPT fragment stage: emission-absorption along the ray segment between the front and back
// faces, pre-integrated with the transfer function folded in: one trilinear lookup of the HAPT
// table (src/render/preintegration.h, haptTable) by front scalar, back scalar and chord, giving the
// segment's mean colour and mean relative extinction a; alpha = 1 - exp(-a L) is exact.
// The segment arrives as one vec3 (hapt.geom): the transfer coordinates of both ends and their
// depths; the chord length is the depth difference times the length of the pixel's eye ray per
// unit depth. MFEM_HAPT_PERSPECTIVE selects the perspective encoding (no branch).
#include "render_units.glsl"
in vec3 segment;  // hapt.geom: transfer coordinates and depths of the ray's segment
// x = front, y = back transfer coordinate, z = haptChordCoordinate(L) at texel centres k / (slices - 1)
layout(binding = MFEM_RENDER_UNIT_HAPT_TABLE) uniform sampler3D haptTable;
uniform vec2 chordMapping;   // (kHaptChordScale, 1 / g_max): haptChordCoordinate(L) = L / (L + .x) * .y
uniform float opacityScale;  // extinction per world unit at alpha 1
#ifdef MFEM_HAPT_PERSPECTIVE
uniform vec4 rayFromPixel;   // eye ray (x, y) / -z = gl_FragCoord.xy * .xy + .zw
#endif
#ifdef MFEM_HAPT_LIGHTING
flat in vec2 shade;  // hapt.geom: emitted colour C -> C shade.x + white shade.y along the segment
#endif
out vec4 colour;              // premultiplied

void main() {
#ifdef MFEM_HAPT_FILL
  colour = vec4(0.02);
#else
#ifdef MFEM_HAPT_PERSPECTIVE  // segment = (t_f, t_b rho, rho), rho = w_f / w_b
  const vec2 coord = vec2(segment.x, segment.y / segment.z);
  const vec2 ray = gl_FragCoord.xy * rayFromPixel.xy + rayFromPixel.zw;
  const float chord = (1.0 / segment.z - 1.0) / gl_FragCoord.w * sqrt(1.0 + dot(ray, ray));  // (w_b - w_f) |ray|
#else                        // segment = (t_f, t_b, z_f - z_b)
  const vec2 coord = segment.xy;
  const float chord = segment.z;
#endif
  const float L = opacityScale * abs(chord);  // optical length at transfer alpha 1
  const float slices = float(textureSize(haptTable, 0).z);
  const float z = L / (L + chordMapping.x) * chordMapping.y * ((slices - 1.0) / slices) + 0.5 / slices;  // clamped to edge
  const vec4 mean = texture(haptTable, vec3(coord, z));  // mean colour, mean relative extinction
  const float alpha = 1.0 - exp(-mean.a * L);
  colour = vec4(mean.rgb * alpha, alpha);
#ifdef MFEM_HAPT_LIGHTING
  colour.rgb = colour.rgb * shade.x + shade.y * colour.a;  // the integral is linear in C
#endif
#endif
}
