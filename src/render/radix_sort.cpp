#include "render/radix_sort.h"

#include "gl/shader.h"

#include <stdexcept>
#include <utility>

namespace mfem::render {

RadixSort::RadixSort(std::uint32_t count) : count_(count), blocks_((count + kBlock - 1) / kBlock) {
  if (count == 0) throw std::invalid_argument("RadixSort: count must be at least 1");
  const GLsizeiptr bytes = GLsizeiptr(count) * 4;
  for (int i = 0; i < 2; ++i) {
    keys_[i] = gl::Buffer(bytes, nullptr, GL_DYNAMIC_STORAGE_BIT);
    values_[i] = gl::Buffer(bytes, nullptr, GL_DYNAMIC_STORAGE_BIT);
  }
  keys_[0].label("sort.keys");
  values_[0].label("sort.order");
  histogram_ = gl::Buffer(GLsizeiptr(blocks_) * (1 << kDigitBits) * 4, nullptr, 0);
  histogramPass_ = gl::buildProgram({{GL_COMPUTE_SHADER, "render/radix_histogram.comp"}});
  scanPass_ = gl::buildProgram({{GL_COMPUTE_SHADER, "render/radix_scan.comp"}});
  scatterPass_ = gl::buildProgram({{GL_COMPUTE_SHADER, "render/radix_scatter.comp"}});
  histogramShift_ = histogramPass_.uniform("shift");
  histogramCount_ = histogramPass_.uniform("count");
  scanSize_ = scanPass_.uniform("size");
  scatterShift_ = scatterPass_.uniform("shift");
  scatterCount_ = scatterPass_.uniform("count");
  scatterFirst_ = scatterPass_.uniform("firstPass");
  glProgramUniform1ui(scatterPass_.id(), scatterPass_.uniform("fusedScan"), fusedScan() ? 1u : 0u);
}

void RadixSort::sort() {
  const GLuint digits = 1u << kDigitBits;
  glProgramUniform1ui(histogramPass_.id(), histogramCount_, count_);
  glProgramUniform1ui(scatterPass_.id(), scatterCount_, count_);
  glProgramUniform1ui(scanPass_.id(), scanSize_, blocks_ * digits);
  glBindBufferBase(GL_SHADER_STORAGE_BUFFER, 4, histogram_.id());
  int in = 0;
  for (GLuint shift = 0; shift < 32; shift += kDigitBits, in ^= 1) {
    glBindBufferBase(GL_SHADER_STORAGE_BUFFER, 0, keys_[in].id());
    glBindBufferBase(GL_SHADER_STORAGE_BUFFER, 1, values_[in].id());
    glBindBufferBase(GL_SHADER_STORAGE_BUFFER, 2, keys_[in ^ 1].id());
    glBindBufferBase(GL_SHADER_STORAGE_BUFFER, 3, values_[in ^ 1].id());
    glUseProgram(histogramPass_.id());
    glProgramUniform1ui(histogramPass_.id(), histogramShift_, shift);
    glDispatchCompute(blocks_, 1, 1);
    glMemoryBarrier(GL_SHADER_STORAGE_BARRIER_BIT);
    if (!fusedScan()) {
      glUseProgram(scanPass_.id());
      glDispatchCompute(1, 1, 1);
      glMemoryBarrier(GL_SHADER_STORAGE_BARRIER_BIT);
    }
    glUseProgram(scatterPass_.id());
    glProgramUniform1ui(scatterPass_.id(), scatterShift_, shift);
    glProgramUniform1ui(scatterPass_.id(), scatterFirst_, shift == 0 ? 1u : 0u);
    glDispatchCompute(blocks_, 1, 1);
    glMemoryBarrier(GL_SHADER_STORAGE_BARRIER_BIT);
  }
  glMemoryBarrier(GL_VERTEX_ATTRIB_ARRAY_BARRIER_BIT | GL_BUFFER_UPDATE_BARRIER_BIT);
  // 32 / 4 = 8 passes, an even number: the result is back in keys_[0] / values_[0].
  static_assert((32 / kDigitBits) % 2 == 0);
}

}  // namespace mfem::render
