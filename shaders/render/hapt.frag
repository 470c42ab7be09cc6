// HAPT fragment stage: emission-absorption along the ray segment between the front and back
// faces, with partial pre-integration (Moreland and Angel 2004; src/render/preintegration.h).
#include "render_units.glsl"
noperspective in vec4 frontH;
noperspective in float frontInvW;
noperspective in vec4 backH;
noperspective in float backInvW;
layout(binding = MFEM_RENDER_UNIT_TRANSFER) uniform sampler1D transfer;  // 256 RGBA: colour, relative extinction
layout(binding = MFEM_RENDER_UNIT_PSI) uniform sampler2D psiTable;  // psi(gamma_f, gamma_b), x = front
uniform float opacityScale;                      // extinction per world unit at alpha 1
out vec4 colour;                                 // premultiplied

vec4 transferAt(float s) {
  const float n = float(textureSize(transfer, 0));
  return texture(transfer, (s * (n - 1.0) + 0.5) / n);
}

void main() {
#ifdef MFEM_HAPT_FILL
  colour = vec4(0.02);
#else
  const vec4 front = frontH / frontInvW, back = backH / backInvW;
  const float len = distance(front.xyz, back.xyz);
  const vec4 tf = transferAt(front.w), tb = transferAt(back.w);
  const float tauF = tf.a * opacityScale * len, tauB = tb.a * opacityScale * len;
  const float zeta = exp(-0.5 * (tauF + tauB));
  const vec2 gamma = vec2(tauF, tauB) / (1.0 + vec2(tauF, tauB));
  const vec2 n = vec2(textureSize(psiTable, 0));
  const float psi = texture(psiTable, (gamma * (n - 1.0) + 0.5) / n).r;
  colour = vec4(tf.rgb * (1.0 - psi) + tb.rgb * (psi - zeta), 1.0 - zeta);
#endif
}
