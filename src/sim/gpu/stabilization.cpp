#include "sim/gpu/stabilization.h"

#include "gl/shader.h"
#include "sim/gpu/layout.h"

#include <algorithm>
#include <limits>

namespace mfem::sim::gpu {

Stabilization::Stabilization(const core::PointData& data, const ForceMatrices& out, ShellFit fit)
    : tets_(uploadTetData(data)),
      points_(GLsizei(data.size())),
      tetCount_(GLsizei(data.tets.size())),
      strainForceMatrices_(makeVec4TextureBuffer(3 * data.size(), "stabilization.strainForceMatrices")),
      gradient_(makeVec4TextureBuffer(3 * data.size(), "stabilization.gradient")),
      tetDifference_(makeVec4TextureBuffer(3 * std::max<std::size_t>(data.tets.size(), 1), "stabilization.tetDifference")),
      tetForce_(makeVec4TextureBuffer(data.size(), "stabilization.tetForce")),
      shellPoints_(GLsizei(data.shellPoints.size())),
      fitInStrain_(shellPoints_ > 0 && (fit == ShellFit::InStrain ||
                                        (fit == ShellFit::Auto &&  // that STRAIN variant writes 2 storage blocks: the clock's, the predictions
                                         gl::getInteger(GL_MAX_VERTEX_SHADER_STORAGE_BLOCKS) >= 2 &&
                                         kShellFitInStrainShare * data.shellPoints.size() <= data.size()))),
      shellPrediction_(makeVec4TextureBuffer(std::max<std::size_t>(data.shellStencil.size(), 1), "stabilization.shellPrediction")),
      strainCapture_(gl::TransformFeedback::create()),
      tetCapture_(gl::TransformFeedback::create()),
      stabilizeCapture_(gl::TransformFeedback::create()),
      noAttributes_(gl::VertexArray::create()),
      stabilizePass_(gl::buildProgram({{GL_VERTEX_SHADER, "sim/stabilize.vert"}}, {},
                                      {"g0", "g1", "g2", "gl_NextBuffer", "tetForce"}, GL_INTERLEAVED_ATTRIBS)),
      tetPass_(gl::buildProgram({{GL_VERTEX_SHADER, "sim/tet_difference.vert"}}, {}, {"vd0", "vd1", "vd2"},
                                GL_INTERLEAVED_ATTRIBS)),
      energyPass_(gl::buildProgram({{GL_VERTEX_SHADER, "sim/stabilize_energy.vert"}}, {},
                                   {"g0", "g1", "g2", "gl_NextBuffer", "tetForce"}, GL_INTERLEAVED_ATTRIBS)),
      shellPass_(gl::buildProgram({{GL_COMPUTE_SHADER, "sim/shell_fit.comp"}})),
      shellCount_(shellPass_.uniform("count")),
      stiffness_(stabilizePass_.uniform("stiffness")),
      energyStiffness_(energyPass_.uniform("stiffness")) {
  glTransformFeedbackBufferBase(strainCapture_.id(), 0, strainForceMatrices_.buffer.id());
  glTransformFeedbackBufferBase(strainCapture_.id(), 1, gradient_.buffer.id());
  glTransformFeedbackBufferBase(tetCapture_.id(), 0, tetDifference_.buffer.id());
  glTransformFeedbackBufferBase(stabilizeCapture_.id(), 0, out.storage.buffer.id());
  glTransformFeedbackBufferBase(stabilizeCapture_.id(), 1, tetForce_.buffer.id());
}

void Stabilization::bindShell() const {
  glBindTextureUnit(layout::kUnitShellOffset, tets_.shellOffset.view.id());
  glBindTextureUnit(layout::kUnitShellStencilPoint, tets_.shellStencilPoint.view.id());
  glBindTextureUnit(layout::kUnitShellStencil, tets_.shellStencil.view.id());
  glBindTextureUnit(layout::kUnitShellInverse, tets_.shellInverse.view.id());
  glBindTextureUnit(layout::kUnitShellGatherOffset, tets_.shellGatherOffset.view.id());
  glBindTextureUnit(layout::kUnitShellGather, tets_.shellGather.view.id());
  glBindTextureUnit(layout::kUnitShellPrediction, shellPrediction_.view.id());
}

void Stabilization::bindShellFit() const {
  bindShell();
  glBindBufferBase(GL_SHADER_STORAGE_BUFFER, layout::kSsboShellPrediction, shellPrediction_.buffer.id());
}

void Stabilization::run(double k) const {
  glProgramUniform1f(stabilizePass_.id(), stiffness_, float(k));
  glBindTextureUnit(layout::kUnitForceMatrix, strainForceMatrices_.view.id());
  glBindTextureUnit(layout::kUnitGradient, gradient_.view.id());
  glBindTextureUnit(layout::kUnitTetPairOffset, tets_.pairOffset.view.id());
  glBindTextureUnit(layout::kUnitTetPairs, tets_.pairs.view.id());
  glBindTextureUnit(layout::kUnitTetPairData, tets_.pairData.view.id());
  glBindTextureUnit(layout::kUnitTetForce, 0);  // h is being captured
  bindShellFit();  // the shell data STABILIZE reads; the SSBO for SHELL_FIT
  if (shellPoints_ > 0 && !fitInStrain_) {
    glUseProgram(shellPass_.id());
    glUniform1i(shellCount_, shellPoints_);
    glDispatchCompute(GLuint((shellPoints_ + layout::kComputeGroup - 1) / layout::kComputeGroup), 1, 1);
  }
  if (shellPoints_ > 0) glMemoryBarrier(GL_TEXTURE_FETCH_BARRIER_BIT);  // STABILIZE reads the predictions as texels
  runCapture(stabilizePass_, noAttributes_, stabilizeCapture_, points_);
  glBindTextureUnit(layout::kUnitForceMatrix, 0);  // FORCE binds G' there
}

void Stabilization::addEnergy(const StaticData& data, double k) const {
  glBindTextureUnit(layout::kUnitTetCorners, data.tetCorners.view.id());
  glBindTextureUnit(layout::kUnitTetGradientVolume, tets_.gradientVolume.view.id());
  glBindTextureUnit(layout::kUnitGradient, gradient_.view.id());
  glBindTextureUnit(layout::kUnitTetDifference, 0);  // VD is being captured
  runCapture(tetPass_, noAttributes_, tetCapture_, tetCount_);

  glProgramUniform1f(energyPass_.id(), energyStiffness_, float(k));
  glBindTextureUnit(layout::kUnitForceMatrix, strainForceMatrices_.view.id());
  glBindTextureUnit(layout::kUnitSelfVectorVolume, data.selfVectorVolume.view.id());
  glBindTextureUnit(layout::kUnitPointTetOffset, tets_.pointTetOffset.view.id());
  glBindTextureUnit(layout::kUnitPointTets, tets_.pointTets.view.id());
  glBindTextureUnit(layout::kUnitTetDifference, tetDifference_.view.id());
  glBindTextureUnit(layout::kUnitTetForce, 0);
  bindShell();  // the last SHELL_FIT's predictions, of the same records
  runCapture(energyPass_, noAttributes_, stabilizeCapture_, points_);
  glBindTextureUnit(layout::kUnitForceMatrix, 0);
}

std::size_t Stabilization::bytes() const {
  std::size_t b = tets_.bytes;
  for (const TextureBuffer* t : {&strainForceMatrices_, &gradient_, &tetDifference_, &tetForce_, &shellPrediction_})
    b += std::size_t(t->buffer.size());
  return b;
}

void Stabilization::poison() const {
  const float nan = std::numeric_limits<float>::quiet_NaN();
  const float texel[4] = {nan, nan, nan, nan};
  for (const TextureBuffer* t : {&strainForceMatrices_, &gradient_, &tetDifference_, &tetForce_, &shellPrediction_})
    glClearNamedBufferData(t->buffer.id(), GL_RGBA32F, GL_RGBA, GL_FLOAT, texel);
}

}  // namespace mfem::sim::gpu
