// Picking without readback (docs/DESIGN.md section 3), three dispatches over the read set's positions:
//   stage 0: atomicMin of the float bits of each point's distance to the ray (points in front of
//            the origin only; non-negative floats order like their bit patterns);
//   stage 1: atomicMin of the index among the points whose distance bits equal the minimum
//            (ties go to the lowest index);
//   stage 2: one invocation stores the pick depth t = dot(x - origin, direction) and found = 1,
//            unless that point lies farther than maxDistance from the ray (then nothing is picked).
// The caller resets the record (pick_record.glsl) to distanceBits = index = MFEM_PICK_NONE, the rest 0,
// before stage 0 and puts a shader-storage barrier between stages. Pass FORCE reads the record as a texture buffer.
#include "../common/layout.glsl"
#define MFEM_PICK_RECORD_STORAGE
#include "../common/pick_record.glsl"

layout(local_size_x = MFEM_COMPUTE_GROUP) in;

layout(binding = MFEM_UNIT_POSITION) uniform samplerBuffer positions;

uniform vec3 rayOrigin;     // world, m
uniform vec3 rayDirection;  // unit length
uniform int count;          // #points
uniform float maxDistance;  // m: a nearest point farther from the ray than this is not picked
uniform int stage;

void main() {
  int i = int(gl_GlobalInvocationID.x);
  if (stage == 2) {
    if (i == 0 && record.index != MFEM_PICK_NONE && uintBitsToFloat(record.distanceBits) <= maxDistance) {
      vec3 x = texelFetch(positions, int(record.index)).xyz;
      record.depth = dot(x - rayOrigin, rayDirection);
      record.found = 1u;
    }
    return;
  }
  if (i >= count) return;
  vec3 offset = texelFetch(positions, i).xyz - rayOrigin;
  float t = dot(offset, rayDirection);
  if (!(t > 0.0)) return;
  uint bits = floatBitsToUint(length(offset - t * rayDirection));
  if (stage == 0) atomicMin(record.distanceBits, bits);
  else if (bits == record.distanceBits) atomicMin(record.index, uint(i));
}
