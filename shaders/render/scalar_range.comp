// The simulation scalar's range over all points, on the GPU (no readback): each workgroup reduces
// its values in shared memory, then one invocation per group atomicMin / atomicMax-es the
// order-preserving bits into the range buffer, which the caller reset to {0xffffffff, 0}.
// Non-finite values are skipped. The render passes read the result as the ScalarRange uniform
// block (render_layout.glsl).
#include "render_layout.glsl"
layout(local_size_x = 256) in;
layout(std430, binding = MFEM_RENDER_SSBO_RANGE) buffer Range { uint lowBits, highBits; } range;
uniform uint count;  // #V

shared float low[256], high[256];

void main() {
  const uint i = gl_GlobalInvocationID.x, l = gl_LocalInvocationID.x;
  float v = i < count ? texelFetch(scalar, int(i) * scalarLayout.x + scalarLayout.y).r : 0.0;
  const bool valid = i < count && !isnan(v) && !isinf(v);
  low[l] = valid ? v : 3.0e38;
  high[l] = valid ? v : -3.0e38;
  barrier();
  for (uint stride = 128u; stride > 0u; stride >>= 1) {
    if (l < stride) {
      low[l] = min(low[l], low[l + stride]);
      high[l] = max(high[l], high[l + stride]);
    }
    barrier();
  }
  if (l == 0u && low[0] <= high[0]) {
    atomicMin(range.lowBits, orderedBits(low[0]));
    atomicMax(range.highBits, orderedBits(high[0]));
  }
}
