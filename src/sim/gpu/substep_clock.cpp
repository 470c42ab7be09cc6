#include "sim/gpu/substep_clock.h"

#include "sim/gpu/layout.h"

#include <cstddef>
#include <cstdint>
#include <stdexcept>
#include <string>

namespace mfem::sim::gpu {
namespace {

struct ClockWords {  // the buffer's layout (substep_clock.glsl)
  std::uint32_t stiffeningBits[2] = {0, 0};
  float dt[2] = {0.0f, 0.0f};
  float elapsed[2] = {0.0f, 0.0f};
  float fraction = 1.0f;
  float padding = 0.0f;
};
static_assert(sizeof(ClockWords) == 32 && SubstepClock::kFractionOffset == offsetof(ClockWords, fraction));

void requireVertexStorageBlocks() {
  const GLint blocks = gl::getInteger(GL_MAX_VERTEX_SHADER_STORAGE_BLOCKS);
  if (blocks < 1)
    throw std::runtime_error("GPU solver: the substep clock needs shader storage blocks in vertex shaders "
                             "(GL_MAX_VERTEX_SHADER_STORAGE_BLOCKS is " + std::to_string(blocks) + ")");
}

}  // namespace

SubstepClock::SubstepClock() : buffer_((requireVertexStorageBlocks(), sizeof(ClockWords)), nullptr) {
  buffer_.label("substepClock");
}

void SubstepClock::beginFrame(const SubstepPlan& plan) const {
  ClockWords words;
  words.dt[0] = words.dt[1] = float(plan.dt);
  glMemoryBarrier(GL_BUFFER_UPDATE_BARRIER_BIT);  // after the last frame's FORCE writes
  glNamedBufferSubData(buffer_.id(), 0, sizeof(words), &words);
  slot_ = 0;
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
