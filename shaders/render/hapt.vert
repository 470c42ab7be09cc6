// HAPT vertex stage: one point per tet in sorted order; fetches the tet's 4 deformed vertices
// (to eye space) and normalised scalars (MFEM_HAPT_LIGHTING: and distances to the surface).
#include "render_layout.glsl"
layout(location = 0) in uint tetId;
uniform mat4 view;
out Tet {
  vec3 eye[4];
  float s[4];
#ifdef MFEM_HAPT_LIGHTING
  float d[4];  // distance to the surface: the shading normal's fallback
#endif
} tet;

void main() {
  const uvec4 v = texelFetch(tets, int(tetId));
  for (int i = 0; i < 4; ++i) {
    tet.eye[i] = (view * vec4(texelFetch(position, int(v[i])).xyz, 1.0)).xyz;
    tet.s[i] = normalisedScalar(v[i]);
#ifdef MFEM_HAPT_LIGHTING
    tet.d[i] = texelFetch(distanceToSurface, int(v[i])).r;
#endif
  }
  gl_Position = vec4(0.0);
}
