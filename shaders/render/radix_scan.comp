// Radix pass 2: exclusive prefix sum of the histogram in digit-major order, in place, by one work
// group: each thread sums a contiguous chunk, the chunk sums are scanned in shared memory.
layout(local_size_x = 1024) in;
layout(std430, binding = 4) buffer Histogram { uint histogram[]; };
uniform uint size;

shared uint partial[1024];

void main() {
  const uint t = gl_LocalInvocationID.x;
  const uint chunk = (size + 1023u) / 1024u;
  const uint begin = min(t * chunk, size), end = min(begin + chunk, size);
  uint sum = 0u;
  for (uint i = begin; i < end; ++i) sum += histogram[i];
  partial[t] = sum;
  barrier();
  for (uint offset = 1u; offset < 1024u; offset <<= 1) {
    const uint add = t >= offset ? partial[t - offset] : 0u;
    barrier();
    partial[t] += add;
    barrier();
  }
  uint running = partial[t] - sum;
  for (uint i = begin; i < end; ++i) {
    const uint c = histogram[i];
    histogram[i] = running;
    running += c;
  }
}
