// HAPT geometry stage (Shirley-Tuchman classification). Class 1: one projected vertex inside the
// triangle of the other three -> 3 triangles around it. Class 2: two projected edges cross ->
// 4 triangles around the crossing. Degenerate projections (a vertex on an edge, two vertices
// coinciding, a face edge-on) are class 1 with a zero barycentric; zero-area triangles rasterise
// nothing. The thick vertex carries the front and back points of the ray through it, found with
// perspective-correct parameters; every vertex passes its segment (below), from which the fragment
// stage recovers the exact front and back depths and scalars of its ray.
layout(points) in;
layout(triangle_strip, max_vertices = 8) out;
in Tet {
  vec3 eye[4];
  float s[4];
#ifdef MFEM_HAPT_LIGHTING
  float d[4];
#endif
} tet[];
uniform mat4 projection;
// The ray segment through this vertex (hapt.frag), perspective-correct: 3 floats instead of the
// 4 a noperspective encoding needs. t: transfer coordinates of the front and back scalars.
// MFEM_HAPT_PERSPECTIVE: (t_f, t_b rho, rho) with rho = w_f / w_b; the emitted position is the
// front point, so after interpolation t_b = y / z, w_f = 1 / gl_FragCoord.w and w_b = w_f / rho.
// Orthographic: (t_f, t_b, z_f - z_b).
out vec3 segment;
#ifdef MFEM_HAPT_LIGHTING
// Gradient shading (RenderSettings::Lighting): n = the tet's gradient of the scalar (constant for a
// linear scalar), else of the distance to the surface where the scalar spans <= flatSpan over the
// tet, else n = l. Headlight along the view axis: l = h = eye +z, so the factor is per tet.
uniform vec4 lighting;  // ambient, diffuse, specular, shininess
uniform float flatSpan;
flat out vec2 shade;    // (ambient + diffuse |n.l|, specular |n.h|^shininess)
vec2 tetShade = vec2(1.0, 0.0);  // set by main() before any vertex is emitted

float span(vec4 v) { return max(max(v.x, v.y), max(v.z, v.w)) - min(min(v.x, v.y), min(v.z, v.w)); }

// The gradient of the linear interpolant of v over the tet, times the tet's signed 6 x volume.
vec3 scaledGradient(vec4 v) {
  const vec3 e1 = tet[0].eye[1] - tet[0].eye[0], e2 = tet[0].eye[2] - tet[0].eye[0], e3 = tet[0].eye[3] - tet[0].eye[0];
  return (v.y - v.x) * cross(e2, e3) + (v.z - v.x) * cross(e3, e1) + (v.w - v.x) * cross(e1, e2);
}

vec2 shadeOfTet() {
  const vec4 s = vec4(tet[0].s[0], tet[0].s[1], tet[0].s[2], tet[0].s[3]);
  const vec4 d = vec4(tet[0].d[0], tet[0].d[1], tet[0].d[2], tet[0].d[3]);
  const vec3 g = span(s) > flatSpan ? scaledGradient(s) : span(d) > flatSpan ? scaledGradient(d) : vec3(0.0, 0.0, 1.0);
  const float nl = length(g) > 0.0 ? abs(g.z) / length(g) : 1.0;
  return vec2(lighting.x + lighting.y * nl, lighting.z * pow(nl, lighting.w));
}
#endif

// Normalised scalar s -> coordinate of the 256-texel transfer texture (texel centres at s = i / 255);
// affine, so it commutes with the interpolation.
const float kTransferScale = 255.0 / 256.0, kTransferOffset = 0.5 / 256.0;
const float kInsideTolerance = 1e-6;  // barycentric slack so on-edge vertices count as class 1

vec4 clip[4];
vec2 ndc[4];

float cross2(vec2 a, vec2 b) { return a.x * b.y - a.y * b.x; }

void emitPoints(vec3 eyeA, float sA, vec3 eyeB, float sB) {
  if (eyeB.z > eyeA.z) {  // A is the front (nearer the eye, larger z)
    vec3 e = eyeA; eyeA = eyeB; eyeB = e;
    float s = sA; sA = sB; sB = s;
  }
  const vec2 t = vec2(sA, sB) * kTransferScale + kTransferOffset;
#ifdef MFEM_HAPT_PERSPECTIVE
  const float rho = eyeA.z / eyeB.z;  // w = -z
  segment = vec3(t.x, t.y * rho, rho);
#else
  segment = vec3(t, eyeA.z - eyeB.z);
#endif
#ifdef MFEM_HAPT_LIGHTING
  shade = tetShade;
#endif
  gl_Position = projection * vec4(eyeA, 1.0);
  EmitVertex();
}

void emitVertex(int i) { emitPoints(tet[0].eye[i], tet[0].s[i], tet[0].eye[i], tet[0].s[i]); }

// Barycentrics of ndc[i] in the triangle (j, k, l); min component = how far inside.
vec3 barycentric(int i, int j, int k, int l) {
  const float area = cross2(ndc[k] - ndc[j], ndc[l] - ndc[j]);
  if (abs(area) < 1e-12) return vec3(-1.0);
  const float u = cross2(ndc[i] - ndc[j], ndc[l] - ndc[j]) / area;
  const float v = cross2(ndc[k] - ndc[j], ndc[i] - ndc[j]) / area;
  return vec3(1.0 - u - v, u, v);
}

void classOne(int i, int j, int k, int l, vec3 b) {
  const vec3 persp = b / vec3(clip[j].w, clip[k].w, clip[l].w);  // screen -> 3D barycentrics
  const vec3 lambda = persp / (persp.x + persp.y + persp.z);
  const vec3 faceEye = lambda.x * tet[0].eye[j] + lambda.y * tet[0].eye[k] + lambda.z * tet[0].eye[l];
  const float faceS = dot(lambda, vec3(tet[0].s[j], tet[0].s[k], tet[0].s[l]));
  emitVertex(l);
  emitVertex(j);
  emitPoints(tet[0].eye[i], tet[0].s[i], faceEye, faceS);
  emitVertex(k);
  emitVertex(l);
  EndPrimitive();
}

// Point on edge (a, b) at screen parameter s, perspective-correct.
void onEdge(int a, int b, float s, out vec3 eye, out float value) {
  const float u = s * clip[a].w / ((1.0 - s) * clip[b].w + s * clip[a].w);
  eye = mix(tet[0].eye[a], tet[0].eye[b], u);
  value = mix(tet[0].s[a], tet[0].s[b], u);
}

void classTwo() {
  const ivec4 pairs[3] = ivec4[3](ivec4(0, 1, 2, 3), ivec4(0, 2, 1, 3), ivec4(0, 3, 1, 2));
  float bestMargin = -1e30;
  ivec4 e = pairs[0];
  vec2 st = vec2(0.5);
  for (int p = 0; p < 3; ++p) {
    const ivec4 q = pairs[p];
    const vec2 ab = ndc[q.y] - ndc[q.x], cd = ndc[q.w] - ndc[q.z], ac = ndc[q.z] - ndc[q.x];
    const float denom = cross2(ab, cd);
    if (abs(denom) < 1e-12) continue;
    const vec2 candidate = vec2(cross2(ac, cd), cross2(ac, ab)) / denom;
    const float margin = min(min(candidate.x, 1.0 - candidate.x), min(candidate.y, 1.0 - candidate.y));
    if (margin > bestMargin) bestMargin = margin, e = q, st = candidate;
  }
  st = clamp(st, 0.0, 1.0);
  vec3 eyeAB, eyeCD;
  float sAB, sCD;
  onEdge(e.x, e.y, st.x, eyeAB, sAB);
  onEdge(e.z, e.w, st.y, eyeCD, sCD);
  emitVertex(e.x);
  emitPoints(eyeAB, sAB, eyeCD, sCD);
  emitVertex(e.z);
  emitVertex(e.y);
  EndPrimitive();
  emitVertex(e.y);
  emitPoints(eyeAB, sAB, eyeCD, sCD);
  emitVertex(e.w);
  emitVertex(e.x);
  EndPrimitive();
}

void main() {
  for (int i = 0; i < 4; ++i) {
    clip[i] = projection * vec4(tet[0].eye[i], 1.0);
    if (clip[i].w <= 0.0) return;  // behind the eye: not drawn (documented in renderer.h)
    ndc[i] = clip[i].xy / clip[i].w;
  }
#ifdef MFEM_HAPT_LIGHTING
  tetShade = shadeOfTet();
#endif
  const ivec4 others[4] = ivec4[4](ivec4(0, 1, 2, 3), ivec4(1, 0, 2, 3), ivec4(2, 0, 1, 3), ivec4(3, 0, 1, 2));
  int best = -1;
  vec3 bestB = vec3(-1.0);
  for (int c = 0; c < 4; ++c) {
    const ivec4 o = others[c];
    const vec3 b = barycentric(o.x, o.y, o.z, o.w);
    if (min(b.x, min(b.y, b.z)) > min(bestB.x, min(bestB.y, bestB.z))) best = c, bestB = b;
  }
  if (best >= 0 && min(bestB.x, min(bestB.y, bestB.z)) >= -kInsideTolerance) {
    const ivec4 o = others[best];
    classOne(o.x, o.y, o.z, o.w, bestB);
  } else {
    classTwo();
  }
}
