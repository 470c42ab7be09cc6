// HAPT fragment stage: emission-absorption along the ray segment between the front and back
// faces, with partial pre-integration (Moreland and Angel 2004; src/render/preintegration.h).
// The segment arrives as one vec3 (hapt.geom): the transfer coordinates of both ends and their
// depths; the chord length is the depth difference times the length of the pixel's eye ray per
// unit depth. MFEM_HAPT_PERSPECTIVE selects the perspective encoding (no branch).
#include "render_units.glsl"
in vec3 segment;  // hapt.geom: transfer coordinates and depths of the ray's segment
layout(binding = MFEM_RENDER_UNIT_TRANSFER) uniform sampler1D transfer;  // 256 RGBA: colour, relative extinction
layout(binding = MFEM_RENDER_UNIT_PSI) uniform sampler2D psiTable;  // psi(gamma_f, gamma_b), x = front
uniform float opacityScale;  // extinction per world unit at alpha 1
#ifdef MFEM_HAPT_PERSPECTIVE
uniform vec4 rayFromPixel;   // eye ray (x, y) / -z = gl_FragCoord.xy * .xy + .zw
#endif
#ifdef MFEM_HAPT_LIGHTING
flat in vec2 shade;  // hapt.geom: emitted colour C -> C shade.x + white shade.y along the segment
#endif
out vec4 colour;              // premultiplied

const float kPsiSize = 128.0;  // kPsiTableSize (renderer_gpu.h)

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
  const float extinction = opacityScale * abs(chord);  // tau at transfer alpha 1
  const vec4 tf = texture(transfer, coord.x), tb = texture(transfer, coord.y);
  const vec2 tau = vec2(tf.a, tb.a) * extinction;
  const float zeta = exp(-0.5 * (tau.x + tau.y));
  const vec2 gamma = tau / (1.0 + tau);
  const float psi = texture(psiTable, gamma * ((kPsiSize - 1.0) / kPsiSize) + 0.5 / kPsiSize).r;
  colour = vec4(tf.rgb * (1.0 - psi) + tb.rgb * (psi - zeta), 1.0 - zeta);
#ifdef MFEM_HAPT_LIGHTING
  colour.rgb = colour.rgb * shade.x + shade.y * colour.a;  // the integral is linear in C
#endif
#endif
}
