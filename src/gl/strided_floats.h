#pragma once
// A per-element float inside a GL buffer of floats: element i's value is float i * stride + offset.
// The owner of the buffer hands these out (e.g. GpuSolver::scalarView) so nobody else has to know
// its layout; readers bind an R32F texture-buffer view of the whole buffer and fetch that index.
#include "gl/handles.h"

namespace mfem::gl {

struct StridedFloats {
  const Buffer* buffer = nullptr;
  int stride = 1;  // floats between consecutive elements' values (>= 1)
  int offset = 0;  // float index of element 0's value (0 <= offset < stride)
};

}  // namespace mfem::gl
