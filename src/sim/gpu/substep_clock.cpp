#include "sim/gpu/substep_clock.h"

#include "sim/gpu/layout.h"
#include "sim/gpu/static_data.h"

#include <algorithm>

#include <cmath>
#include <cstddef>
#include <cstdint>
#include <limits>
#include <stdexcept>
#include <string>

namespace mfem::sim::gpu {
namespace {

struct ClockWords {  // the buffer's header (substep_clock.glsl); the per-point records follow
  std::uint32_t stiffeningBits[2] = {0, 0};
  float dt[2] = {0.0f, 0.0f};
  float elapsed[2] = {0.0f, 0.0f};
  float fraction = 1.0f;
  std::uint32_t padding = 0;
  std::uint32_t rowsBits[2] = {0, 0};
  std::uint32_t rowsDispatch[6] = {0, 1, 1, 0, 1, 1};  // {x, y, z} per slot; STRAIN sets x
};
static_assert(sizeof(ClockWords) == SubstepClock::kGuardPointOffset &&
              SubstepClock::kFractionOffset == offsetof(ClockWords, fraction) &&
              SubstepClock::kRowsDispatchOffset == offsetof(ClockWords, rowsDispatch));

void requireVertexStorageBlocks() {
  const GLint blocks = gl::getInteger(GL_MAX_VERTEX_SHADER_STORAGE_BLOCKS);
  if (blocks < 1)
    throw std::runtime_error("GPU solver: the substep clock needs shader storage blocks in vertex shaders "
                             "(GL_MAX_VERTEX_SHADER_STORAGE_BLOCKS is " + std::to_string(blocks) + ")");
}

}  // namespace

SubstepClock::SubstepClock(std::size_t points)
    : buffer_((requireVertexStorageBlocks(), GLsizeiptr(kGuardPointOffset + points * 2 * sizeof(float))), nullptr),
      rows_(gl::buildProgram({{GL_COMPUTE_SHADER, "sim/row_stiffening.comp"}}, {{"MFEM_GUARD_ROWS"}})),
      rowsSlot_(rows_.uniform("clockSlot")),
      rowsCount_(rows_.uniform("count")),
      rowsRiseScale_(rows_.uniform("riseScale")),
      points_(points) {
  buffer_.label("substepClock");
  const ClockWords words;
  glNamedBufferSubData(buffer_.id(), 0, sizeof(words), &words);
  forgetStretch();
}

void SubstepClock::forgetStretch() const {
  // The largest float as the last stretch: the next STRAIN's clockGuardStretch then adds no growth,
  // as the CPU solver's guard counts none after setState.
  const float record[2] = {std::numeric_limits<float>::max(), 1.0f};
  glClearNamedBufferSubData(buffer_.id(), GL_RG32F, kGuardPointOffset, GLsizeiptr(points_ * 2 * sizeof(float)), GL_RG,
                            GL_FLOAT, record);
}

void SubstepClock::beginFrame(const SubstepPlan& plan) const {
  ClockWords words;  // the header only: the per-point records carry over from the last frame's STRAIN
  words.dt[0] = words.dt[1] = float(plan.dt);
  glMemoryBarrier(GL_BUFFER_UPDATE_BARRIER_BIT);  // after the last frame's FORCE writes
  glNamedBufferSubData(buffer_.id(), 0, sizeof(words), &words);
  slot_ = 0;
}

SubstepClock::StrainUniforms SubstepClock::StrainUniforms::of(const gl::Program& program) {
  return {program.uniform("clockRowsAbove"), program.uniform("clockRowsGroups")};
}

void SubstepClock::setStrainRule(const gl::Program& program, const StrainUniforms& u, double rowsAbove,
                                 double riseScale) const {
  // A limit beyond float (nothing oscillates), or no finite rise scale, never asks for the rows.
  const double limit = std::isfinite(riseScale) ? rowsAbove : std::numeric_limits<double>::infinity();
  glProgramUniform1f(program.id(), u.rowsAbove, float(std::min(limit, double(std::numeric_limits<float>::max()))));
  glProgramUniform1ui(program.id(), u.rowsGroups, GLuint((points_ + layout::kComputeGroup - 1) / layout::kComputeGroup));
  if (std::isfinite(riseScale)) glProgramUniform1f(rows_.id(), rowsRiseScale_, float(riseScale));
}

void SubstepClock::gatherRows(const StaticData& data) const {
  glMemoryBarrier(GL_SHADER_STORAGE_BARRIER_BIT | GL_COMMAND_BARRIER_BIT);  // STRAIN's records and command
  glUseProgram(rows_.id());
  glProgramUniform1i(rows_.id(), rowsSlot_, slot_);
  glProgramUniform1i(rows_.id(), rowsCount_, GLint(points_));
  glBindTextureUnit(layout::kUnitSelfVectorVolume, data.selfVectorVolume.view.id());
  glBindTextureUnit(layout::kUnitReverse, data.reverse.view.id());
  glBindTextureUnit(layout::kUnitReverseOffset, data.reverseOffset.view.id());
  glBindTextureUnit(layout::kUnitStiffnessRows, data.stiffnessRows.view.id());
  glBindBufferBase(GL_SHADER_STORAGE_BUFFER, layout::kSsboClock, buffer_.id());
  glBindBuffer(GL_DISPATCH_INDIRECT_BUFFER, buffer_.id());
  glDispatchComputeIndirect(GLintptr(kRowsDispatchOffset + std::size_t(slot_) * 3 * sizeof(std::uint32_t)));
  glBindBuffer(GL_DISPATCH_INDIRECT_BUFFER, 0);
  glBindBufferBase(GL_SHADER_STORAGE_BUFFER, layout::kSsboClock, 0);
}

SubstepClock::RuleUniforms SubstepClock::RuleUniforms::of(const gl::Program& program) {
  return {program.uniform("clockSlot"),           program.uniform("clockPlanDt"),
          program.uniform("clockFrameTime"),      program.uniform("clockGeometric"),
          program.uniform("clockRestOmegaSquared"), program.uniform("clockDragOmegaSquared"),
          program.uniform("clockDamping"),        program.uniform("clockSpectralSafety"),
          program.uniform("clockCflSafety"),      program.uniform("clockMinSpacing"),
          program.uniform("clockPWaveSpeed")};
}

void SubstepClock::setRule(const gl::Program& program, const RuleUniforms& u, const SubstepPlan& plan,
                           const InFrameGuard& g) {
  const GLuint p = program.id();
  const auto set = [&](GLint location, double value) { glProgramUniform1f(p, location, float(value)); };
  set(u.planDt, plan.dt);
  set(u.frameTime, plan.count * plan.dt);
  glProgramUniform1i(p, u.geometric, g.geometric ? 1 : 0);
  set(u.restOmegaSquared, g.restOmegaSquared);
  set(u.dragOmegaSquared, g.dragOmegaSquared);
  set(u.damping, g.damping);
  set(u.spectralSafety, g.spectralSafety);
  set(u.cflSafety, g.cflSafety);
  set(u.minSpacing, g.minSpacing);
  set(u.pWaveSpeed, g.pWaveSpeed);
}

void SubstepClock::beforeForce() const { glMemoryBarrier(GL_SHADER_STORAGE_BARRIER_BIT); }

void SubstepClock::afterForce() const {
  glMemoryBarrier(GL_SHADER_STORAGE_BARRIER_BIT);  // the next STRAIN's atomics on the cleared slot
  slot_ ^= 1;
}

}  // namespace mfem::sim::gpu
