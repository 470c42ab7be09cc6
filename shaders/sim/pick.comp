// Picking without readback (docs/DESIGN.md section 3), three dispatches over the searched positions
// (the read set's, or the shown vertices a simulation of its own points carries, src/sim/gpu/picker.h):
//   stage 0: atomicMin of the float bits of each point's distance to the ray (points in front of
//            the origin only; non-negative floats order like their bit patterns);
//   stage 1: atomicMin of the index among the points whose distance bits equal the minimum
//            (ties go to the lowest index);
//   stage 2: one invocation stores the pick depth t = dot(x - origin, direction), shown = that
//            index and found = 1, unless that point lies farther than maxDistance from the ray (then
//            nothing is picked). Among shown vertices (carried != 0) index becomes the simulation
//            point p carrying it and offset = x_p - x_shown, so that the drag (drag_centroid.comp adds
//            the centroid's offset to it) pulls the shown vertex, not p, to the mouse ray.
// The caller resets the record (pick_record.glsl) to distanceBits = index = MFEM_PICK_NONE, the rest 0,
// before stage 0 and puts a shader-storage barrier between stages. Pass FORCE reads the record as a texture buffer.
#include "../common/layout.glsl"
#define MFEM_PICK_RECORD_STORAGE
#include "../common/pick_record.glsl"

layout(local_size_x = MFEM_COMPUTE_GROUP) in;

layout(binding = MFEM_UNIT_POSITION) uniform samplerBuffer positions;  // the searched set
layout(binding = MFEM_UNIT_PICK_CARRIER) uniform usamplerBuffer carrier;  // carried != 0 only
layout(binding = MFEM_UNIT_PICK_SIMULATION) uniform samplerBuffer simulationPositions;  // carried != 0 only

uniform vec3 rayOrigin;     // world, m
uniform vec3 rayDirection;  // unit length
uniform int count;          // #points searched
uniform float maxDistance;  // m: a nearest point farther from the ray than this is not picked
uniform int stage;
uniform int carried;        // 1: the searched points are shown vertices, carried by simulation points

void main() {
  int i = int(gl_GlobalInvocationID.x);
  if (stage == 2) {
    if (i == 0 && record.index != MFEM_PICK_NONE && uintBitsToFloat(record.distanceBits) <= maxDistance) {
      vec3 x = texelFetch(positions, int(record.index)).xyz;
      record.depth = dot(x - rayOrigin, rayDirection);
      record.found = 1u;
      record.shown = record.index;
      if (carried != 0) {
        record.index = texelFetch(carrier, int(record.shown)).x;
        record.offset = texelFetch(simulationPositions, int(record.index)).xyz - x;
      }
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
