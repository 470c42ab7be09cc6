#include "sim/gpu/substep_clock.h"

#include "sim/gpu/layout.h"

#include <cstddef>
#include <cstdint>
#include <stdexcept>
#include <string>

namespace mfem::sim::gpu {
namespace {

struct ClockWords {  // the buffer's layout (substep_clock.glsl)
  std::uint32_t stretchBits = 0;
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
      buffer_(sizeof(ClockWords), nullptr) {
  buffer_.label("substepClock");
}

void SubstepClock::beginFrame(const SubstepPlan& plan, const Settings& s, const StabilityScale& scale) const {
  const ClockWords words{0, float(plan.dt), 0.0f, 1.0f};
  glMemoryBarrier(GL_BUFFER_UPDATE_BARRIER_BIT);  // after the last frame's clock.comp writes
  glNamedBufferSubData(buffer_.id(), 0, sizeof(words), &words);
  const GLuint p = program_.id();
  const auto set = [&](const char* name, double value) { glProgramUniform1f(p, program_.uniform(name), float(value)); };
  set("planDt", plan.dt);
  set("frameTime", plan.count * plan.dt);
  glProgramUniform1i(p, program_.uniform("geometric"), s.substepRule == SubstepRule::Geometric ? 1 : 0);
  set("lambda", lameLambda(s.material));
  set("mu", lameMu(s.material));
  set("kv", s.material.kv);
  set("restOmegaSquared", scale.restOmegaSquared);
  set("dragOmegaSquared", s.drag ? s.dragStiffness : 0.0);
  set("damping", s.material.damping);
  set("spectralSafety", kInFrameSpectralSafety);  // the guard is the limit itself (sim::inFrameStableDt)
  set("cflSafety", s.cflSafety);
  set("minSpacing", scale.minSpacing);
  set("pWaveSpeed", pWaveSpeed(s.material));
}

void SubstepClock::tick() const {
  glMemoryBarrier(GL_SHADER_STORAGE_BARRIER_BIT);  // STRAIN's atomics
  glUseProgram(program_.id());
  glBindBufferBase(GL_SHADER_STORAGE_BUFFER, layout::kSsboClock, buffer_.id());
  glDispatchCompute(1, 1, 1);
  glMemoryBarrier(GL_SHADER_STORAGE_BARRIER_BIT);  // FORCE reads the dt, the next STRAIN the cleared stretch
}

}  // namespace mfem::sim::gpu
