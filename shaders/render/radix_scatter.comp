// Radix pass 3: stable scatter. Rank within the block = elements of earlier threads with the same
// digit (a scan of the per-thread digit counts in digit-major order) + this thread's earlier ones.
#include "radix_common.glsl"
layout(local_size_x = 256) in;
layout(std430, binding = 1) readonly buffer ValuesIn { uint valuesIn[]; };
layout(std430, binding = 2) writeonly buffer KeysOut { uint keysOut[]; };
layout(std430, binding = 3) writeonly buffer ValuesOut { uint valuesOut[]; };
uniform uint firstPass;  // 1: values are the element indices (valuesIn is not read)
uniform uint fusedScan;  // 1: histogram holds raw counts; each group sums the offsets it needs

shared uint counts[RADIX_DIGITS * RADIX_THREADS];  // [digit * 256 + thread]
shared uint partial[RADIX_THREADS];
shared uint digitOffset[RADIX_DIGITS];  // global position of this block's first key of each digit

void scanCounts(uint t) {
  const uint begin = t * RADIX_DIGITS;
  uint sum = 0u;
  for (uint i = 0u; i < RADIX_DIGITS; ++i) sum += counts[begin + i];
  partial[t] = sum;
  barrier();
  for (uint offset = 1u; offset < RADIX_THREADS; offset <<= 1) {
    const uint add = t >= offset ? partial[t - offset] : 0u;
    barrier();
    partial[t] += add;
    barrier();
  }
  uint running = partial[t] - sum;
  for (uint i = 0u; i < RADIX_DIGITS; ++i) {
    const uint c = counts[begin + i];
    counts[begin + i] = running;
    running += c;
  }
  barrier();
}

// Offsets from the raw per-block counts (few blocks only: each group reads the whole histogram),
// saving the scan dispatch; otherwise the histogram was scanned in place by radix_scan.comp.
void blockOffsets(uint t, uint block) {
  const uint blocks = gl_NumWorkGroups.x;
  if (t < RADIX_DIGITS) {
    if (fusedScan != 0u) {
      uint total = 0u, before = 0u;
      for (uint b = 0u; b < blocks; ++b) {
        const uint c = histogram[t * blocks + b];
        total += c;
        before += b < block ? c : 0u;
      }
      partial[t] = total;
      digitOffset[t] = before;
    } else {
      digitOffset[t] = histogram[t * blocks + block];
    }
  }
  barrier();
  if (t == 0u && fusedScan != 0u) {
    uint running = 0u;
    for (uint d = 0u; d < RADIX_DIGITS; ++d) {
      digitOffset[d] += running;
      running += partial[d];
    }
  }
  barrier();
}

void main() {
  const uint t = gl_LocalInvocationID.x;
  const uint block = gl_WorkGroupID.x;
  blockOffsets(t, block);
  const uint base = block * RADIX_BLOCK + t * RADIX_PER_THREAD;
  for (uint d = 0u; d < RADIX_DIGITS; ++d) counts[d * RADIX_THREADS + t] = 0u;
  uint keys[RADIX_PER_THREAD];
  for (uint e = 0u; e < RADIX_PER_THREAD; ++e) {
    keys[e] = base + e < count ? keysIn[base + e] : 0u;
    if (base + e < count) counts[digitOf(keys[e]) * RADIX_THREADS + t] += 1u;
  }
  barrier();
  scanCounts(t);
  uint mine[RADIX_DIGITS];
  for (uint d = 0u; d < RADIX_DIGITS; ++d) mine[d] = 0u;
  for (uint e = 0u; e < RADIX_PER_THREAD; ++e) {
    const uint index = base + e;
    if (index >= count) break;
    const uint d = digitOf(keys[e]);
    const uint inBlock = counts[d * RADIX_THREADS + t] - counts[d * RADIX_THREADS] + mine[d];
    mine[d] += 1u;
    const uint target = digitOffset[d] + inBlock;
    keysOut[target] = keys[e];
    valuesOut[target] = firstPass != 0u ? index : valuesIn[index];
  }
}
