#include "sim/gpu/substep_clock.h"

#include "sim/gpu/layout.h"

#include <cstddef>
#include <cstdint>
#include <stdexcept>
#include <string>

namespace mfem::sim::gpu {
namespace {

struct ClockWords {  // the buffer's layout (substep_clock.glsl)
  std::uint32_t stiffeningBits = 0;
  float dt = 0.0f;
  float elapsed = 0.0f;
  float fraction = 1.0f;
};
static_assert(sizeof(ClockWords) == 16 && SubstepClock::kFractionOffset == offsetof(ClockWords, fraction));

void requireVertexStorageBlocks() {
  GLint blocks = 0;
  glGetIntegerv(GL_MAX_VERTEX_SHADER_STORAGE_BLOCKS, &blocks);
  if (blocks < 1)
    throw std::runtime_error("GPU solver: the substep clock needs shader storage blocks in vertex shaders "
                             "(GL_MAX_VERTEX_SHADER_STORAGE_BLOCKS is " + std::to_string(blocks) + ")");
}

}  // namespace

SubstepClock::SubstepClock()
    : program_((requireVertexStorageBlocks(), gl::buildProgram({{GL_COMPUTE_SHADER, "sim/clock.comp"}}))),
      buffer_(sizeof(ClockWords), nullptr),
      uniforms_{program_.uniform("planDt"),           program_.uniform("frameTime"),
                program_.uniform("geometric"),
                program_.uniform("restOmegaSquared"), program_.uniform("dragOmegaSquared"),
                program_.uniform("damping"),          program_.uniform("spectralSafety"),
                program_.uniform("cflSafety"),        program_.uniform("minSpacing"),
                program_.uniform("pWaveSpeed")} {
  buffer_.label("substepClock");
}

void SubstepClock::beginFrame(const SubstepPlan& plan, const InFrameGuard& g) const {
  const ClockWords words{0, float(plan.dt), 0.0f, 1.0f};
  glMemoryBarrier(GL_BUFFER_UPDATE_BARRIER_BIT);  // after the last frame's clock.comp writes
  glNamedBufferSubData(buffer_.id(), 0, sizeof(words), &words);
  const GLuint p = program_.id();
  const Uniforms& u = uniforms_;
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

void SubstepClock::tick() const {
  glMemoryBarrier(GL_SHADER_STORAGE_BARRIER_BIT);  // STRAIN's atomics
  glUseProgram(program_.id());
  glBindBufferBase(GL_SHADER_STORAGE_BUFFER, layout::kSsboClock, buffer_.id());
  glDispatchCompute(1, 1, 1);
  glMemoryBarrier(GL_SHADER_STORAGE_BARRIER_BIT);  // FORCE reads the dt, the next STRAIN the cleared stiffening
}

}  // namespace mfem::sim::gpu
