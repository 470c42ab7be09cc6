// Shared layout of the radix sort passes (render/radix_sort.h): 4-bit digits, blocks of 1024
// elements per work group of 256 threads, 4 consecutive elements per thread.
#define RADIX_DIGITS 16u
#define RADIX_THREADS 256u
#define RADIX_PER_THREAD 4u
#define RADIX_BLOCK (RADIX_THREADS * RADIX_PER_THREAD)

layout(std430, binding = 0) readonly buffer KeysIn { uint keysIn[]; };
layout(std430, binding = 4) buffer Histogram { uint histogram[]; };  // [digit * blocks + block]

uniform uint shift;
uniform uint count;

uint digitOf(uint key) { return (key >> shift) & (RADIX_DIGITS - 1u); }
