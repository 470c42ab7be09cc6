// The pick record (src/sim/gpu/records.h PickRecord; src/sim/gpu/picker.h), 48 bytes: pick.comp
// finds the point nearest the mouse ray, drag_centroid.comp adds the dragged neighbourhood's
// centroid. FORCE and the grab marker read it as an RGBA32UI texture buffer (fetchPickRecord); the
// compute passes that write it #define MFEM_PICK_RECORD_STORAGE before the
// include to get the storage block `record`.
#ifndef MFEM_PICK_RECORD_GLSL
#define MFEM_PICK_RECORD_GLSL

#include "layout.glsl"

struct PickRecord {
  uint distanceBits;  // distance of the nearest point to the ray, m, float bits (MFEM_PICK_NONE: none yet)
  uint index;         // that point p, an index into the read set (MFEM_PICK_NONE: none)
  float depth;        // p's ray parameter t = dot(x_p - origin, direction) at the pick, m
  uint found;         // 1 once a point is picked, else 0
  vec3 offset;        // c - x_p at the grab's first centroid dispatch, world m (0 before it)
  uint offsetSet;     // 1 once offset is stored, 0 after a reset or a new grab
  vec3 centre;        // c: the weighted centroid of p and its forward neighbours, world m (not
                      // "centroid": a GLSL qualifier)
  uint shown;         // the picked vertex among those searched: p, or the rendered vertex p carries
};

// The record from its RGBA32UI texture-buffer view: texel 0 holds the first four fields, texel 1
// offset and offsetSet, texel 2 centre and shown.
PickRecord fetchPickRecord(usamplerBuffer texels) {
  uvec4 hit = texelFetch(texels, 0);
  uvec4 offsetTexel = texelFetch(texels, 1);
  uvec4 centreTexel = texelFetch(texels, 2);
  return PickRecord(hit.x, hit.y, uintBitsToFloat(hit.z), hit.w, uintBitsToFloat(offsetTexel.xyz), offsetTexel.w,
                    uintBitsToFloat(centreTexel.xyz), centreTexel.w);
}

#ifdef MFEM_PICK_RECORD_STORAGE
layout(std430, binding = MFEM_SSBO_PICK) buffer PickBuffer {
  PickRecord record;
};
#endif

#endif
