// Radix pass 1: per block, how many keys have each digit.
#include "radix_common.glsl"
layout(local_size_x = 256) in;

shared uint counts[RADIX_DIGITS];

void main() {
  const uint t = gl_LocalInvocationID.x;
  if (t < RADIX_DIGITS) counts[t] = 0u;
  barrier();
  const uint base = gl_WorkGroupID.x * RADIX_BLOCK + t * RADIX_PER_THREAD;
  for (uint e = 0u; e < RADIX_PER_THREAD; ++e)
    if (base + e < count) atomicAdd(counts[digitOf(keysIn[base + e])], 1u);
  barrier();
  if (t < RADIX_DIGITS) histogram[t * gl_NumWorkGroups.x + gl_WorkGroupID.x] = counts[t];
}
