// Pass FORCE (docs/DESIGN.md section 3): one vertex per sample point p, rasterizer discarded.
// in:  the read set's x_p, v_p (attributes); G_k of pass STRAIN; the reverse CSR (k, d_kp);
//      d_p, m_p, rest X_p, fixed flag; the pick record for dragging (with the centroid and offset
//      of drag_centroid.comp, dispatched before this pass while dragging).
// out: x_p, v_p of the write set after one leap-frog kick-drift substep of dt:
//      f_p = G_p d_p + sum_{(k, d_kp) in R(p)} G_k d_kp, a = f/m + g - c v (+ drag),
//      v += dt a, x += dt v; then fixed points (x = X, v = 0), floor and sphere contacts.
//      dt is the substep clock's (substep_clock.glsl's clockStep, from the stiffening STRAIN measured)
//      when `clocked`, else the uniform; vertex 0 then also advances the clock (clockAdvance).
// Variants (prologue): MFEM_FIXED, MFEM_DRAG, MFEM_FLOOR, MFEM_SPHERE, MFEM_KERNEL_*, and
// MFEM_STABILIZE, where G is pass STABILIZE's G' and f_p also gets its tet force h_p.
#include "../common/layout.glsl"
#include "../common/kernels.glsl"
#include "../common/substep_clock.glsl"
#include "../common/pick_record.glsl"

layout(location = MFEM_LOC_POSITION) in vec4 position;
layout(location = MFEM_LOC_VELOCITY) in vec4 velocity;

layout(binding = MFEM_UNIT_FORCE_MATRIX) uniform samplerBuffer forceMatrices;
layout(binding = MFEM_UNIT_REVERSE) uniform usamplerBuffer reverseNeighbours;
layout(binding = MFEM_UNIT_REVERSE_OFFSET) uniform usamplerBuffer reverseOffset;
layout(binding = MFEM_UNIT_SELF_VECTOR_VOLUME) uniform samplerBuffer selfVectorVolume;
layout(binding = MFEM_UNIT_REST_POSITION_MASS) uniform samplerBuffer restPositionMass;

uniform float dt;       // substep, s (unless clocked)
uniform bool clocked;   // take the substep from the clock (the automatic rule within a frame)
uniform vec3 gravity;   // m/s^2
uniform float damping;  // c, 1/s

#ifdef MFEM_STABILIZE
layout(binding = MFEM_UNIT_TET_FORCE) uniform samplerBuffer tetForces;  // (h_p N, 0)
#endif
#if defined(MFEM_DRAG) || defined(MFEM_FIXED)
layout(binding = MFEM_UNIT_SUPPORT_FIXED) uniform samplerBuffer supportFixed;  // (h, fixed, 0, 0)
#endif
#ifdef MFEM_DRAG
layout(binding = MFEM_UNIT_PICK) uniform usamplerBuffer pick;  // the pick record's view (pick_record.glsl)
uniform bool dragActive;
uniform vec3 dragOrigin;     // target = dragOrigin + dragDirection * pick depth, world m
uniform vec3 dragDirection;
uniform float dragStiffness;  // 1/s^2
#endif
#ifdef MFEM_FLOOR
uniform float floorY;
uniform float floorFriction;
#endif
#ifdef MFEM_SPHERE
uniform vec3 sphereCenter;
uniform float sphereRadius;
#endif

out vec4 outPosition;
out vec4 outVelocity;

mat3 fetchForceMatrix(int k) {
  return mat3(texelFetch(forceMatrices, 3 * k).xyz, texelFetch(forceMatrices, 3 * k + 1).xyz,
              texelFetch(forceMatrices, 3 * k + 2).xyz);
}

void main() {
  int p = gl_VertexID;
  float h = dt;
  if (clocked) {
    h = clockStep();
    if (p == 0) clockAdvance(h);  // before a fixed point's early return
  }
  vec4 restMass = texelFetch(restPositionMass, p);
#ifdef MFEM_DRAG
  PickRecord record = fetchPickRecord(pick);
  bool dragging = dragActive && record.found != 0u;
  int picked = dragging ? int(record.index) : -1;
  float weight = p == picked ? 1.0 : 0.0;
#endif
#ifdef MFEM_FIXED
  if (texelFetch(supportFixed, p).y != 0.0) {
    outPosition = vec4(restMass.xyz, 0.0);
    outVelocity = vec4(0.0);
    return;
  }
#endif
  vec3 f = fetchForceMatrix(p) * texelFetch(selfVectorVolume, p).xyz;
  int end = int(texelFetch(reverseOffset, p + 1).x);
  for (int e = int(texelFetch(reverseOffset, p).x); e < end; ++e) {
    uvec4 pair = texelFetch(reverseNeighbours, e);
    int k = int(pair.w);
    f += fetchForceMatrix(k) * uintBitsToFloat(pair.xyz);
#ifdef MFEM_DRAG
    if (k == picked) {
      float h = texelFetch(supportFixed, k).x;
      weight = dragWeight(distance(restMass.xyz, texelFetch(restPositionMass, k).xyz), h);
    }
#endif
  }
#ifdef MFEM_STABILIZE
  f += texelFetch(tetForces, p).xyz;
#endif
  vec3 v = velocity.xyz;
  vec3 a = f / restMass.w + gravity - damping * v;
#ifdef MFEM_DRAG
  if (dragging) {
    // conservative pull of the neighbourhood's weighted centroid (drag_centroid.comp)
    vec3 target = dragOrigin + dragDirection * record.depth;
    a += weight * dragStiffness * (target + record.offset - record.centre);
  }
#endif
  v += h * a;
  vec3 x = position.xyz + h * v;
#ifdef MFEM_FLOOR
  if (x.y < floorY) {
    x.y = floorY;
    float vn = min(v.y, 0.0);
    v.y -= vn;
    float speed = length(v.xz);
    if (speed > 0.0) v.xz *= max(0.0, speed - floorFriction * -vn) / speed;
  }
#endif
#ifdef MFEM_SPHERE
  vec3 d = x - sphereCenter;
  float r = length(d);
  if (r < sphereRadius) {
    vec3 n = r > 0.0 ? d / r : vec3(0.0, 1.0, 0.0);
    x = sphereCenter + sphereRadius * n;
    v -= min(dot(v, n), 0.0) * n;
  }
#endif
  outPosition = vec4(x, 0.0);
  outVelocity = vec4(v, 0.0);
}
