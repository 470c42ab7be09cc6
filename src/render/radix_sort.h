#pragma once
// Stable LSD radix sort of 32-bit unsigned keys on the GPU (compute shaders, 4-bit digits, 8 passes
// of histogram -> scan -> scatter; the scan is folded into the scatter for small counts). No readback: keys() is written by the caller (a compute pass
// or glNamedBufferSubData), sort() leaves the permutation in order(): order()[r] = index of the
// element with rank r, ties kept in index order, exactly as std::stable_sort of the indices by key.
// keys() is sorted in place as a side effect. GL state touched: the program binding and
// GL_SHADER_STORAGE_BUFFER bindings 0..4.
#include "gl/handles.h"

#include <cstdint>

namespace mfem::render {

class RadixSort {
 public:
  static constexpr std::uint32_t kBlock = 1024;  // elements per work group (256 threads x 4)
  static constexpr int kDigitBits = 4;
  // Up to this many blocks the scatter pass sums the block offsets itself and the scan dispatch is
  // skipped (2 dispatches per pass instead of 3: dispatch overhead dominates small sorts).
  static constexpr std::uint32_t kFusedScanBlocks = 64;

  explicit RadixSort(std::uint32_t count);  // count >= 1; throws std::invalid_argument otherwise
  std::uint32_t count() const { return count_; }
  const gl::Buffer& keys() const { return keys_[0]; }    // #count uint32
  const gl::Buffer& order() const { return values_[0]; } // #count uint32, valid after sort()
  void sort();
  bool fusedScan() const { return blocks_ <= kFusedScanBlocks; }

 private:
  std::uint32_t count_, blocks_;
  gl::Buffer keys_[2], values_[2], histogram_;
  gl::Program histogramPass_, scanPass_, scatterPass_;
  GLint histogramShift_ = -1, histogramCount_ = -1, scanSize_ = -1;
  GLint scatterShift_ = -1, scatterCount_ = -1, scatterFirst_ = -1;
};

}  // namespace mfem::render
