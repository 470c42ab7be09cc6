#pragma once
// SubstepClock: the automatic substep rule re-applied inside a frame, on the GPU, with no readback
// (docs/DESIGN.md section 3). The frame's plan comes from a stiffening a frame or two old (the
// watchdog's); a hard pull on a soft body can stiffen it past that plan within the frame. So under
// the automatic rule (settings.substeps == 0) every substep's STRAIN atomicMax-es the guard's
// stiffening of every point (core::guardStiffening: r_i times the stretchStiffening of its own
// stretch) into the clock buffer, and FORCE turns it into that substep's
//   dt = min(plan.dt, the frame's last substep dt, sim::inFrameStableDt at that stiffening, frame time left)
// (every invocation the same, substep_clock.glsl's clockStep) instead of its dt uniform; its vertex
// 0 writes the next substep's slot of the buffer (the dt, the elapsed time, a cleared stiffening), so
// the clock needs no pass of its own. Within a frame the step never lengthens again, as the CPU's
// re-split never splits coarser. The frame still runs plan.count substeps: when they had to be
// shorter it simulates less than its time (slow motion for that frame) but takes no unstable step,
// and the next plan follows the stretch.
#include "gl/handles.h"
#include "gl/shader.h"
#include "sim/core/settings.h"
#include "sim/core/step_policy.h"

#include <cstddef>

namespace mfem::sim::gpu {

class SubstepClock {
 public:
  // Throws std::runtime_error when vertex shaders have no storage blocks (STRAIN and FORCE use one).
  SubstepClock();

  // Starts a frame of plan.count substeps of at most plan.dt: writes (glNamedBufferSubData) slot 0 =
  // {stiffening 0, dt plan.dt, elapsed 0} and fraction 1. Called for every frame; FORCE only reads
  // the clock when told to (ForcePass::run), with the frame's rule set once (ForcePass::setClockRule).
  void beginFrame(const SubstepPlan& plan) const;
  // The slot this substep's STRAIN and FORCE use (clockSlot, 0 at the frame start).
  int slot() const { return slot_; }
  // FORCE's clock uniforms (substep_clock.glsl), their locations in one program, looked up when the
  // program is built (ForcePass), so a rebuilt program never gets another's locations.
  struct RuleUniforms {
    GLint slot = -1, planDt = -1, frameTime = -1, geometric = -1, restOmegaSquared = -1, dragOmegaSquared = -1,
          damping = -1, spectralSafety = -1, cflSafety = -1, minSpacing = -1, pWaveSpeed = -1;
    static RuleUniforms of(const gl::Program& program);
  };
  // Sets the frame's rule on `program` (the plan's dt and frame time, the step policy's guard,
  // StepPolicy::guard); the slot is set per substep.
  static void setRule(const gl::Program& program, const RuleUniforms& u, const SubstepPlan& plan,
                      const InFrameGuard& guard);
  // Between STRAIN (and the stabilisation) and FORCE: orders STRAIN's atomics before FORCE's reads.
  void beforeForce() const;
  // After FORCE: orders its vertex 0's writes before the next STRAIN and moves to the other slot.
  void afterForce() const;

  // std430 {uint stiffeningBits[2]; float dt[2]; float elapsed[2]; float fraction} (substep_clock.glsl).
  const gl::Buffer& buffer() const { return buffer_; }
  static constexpr std::size_t kFractionOffset = 24;  // bytes: the simulated fraction of the frame's time
  std::size_t bytes() const { return std::size_t(buffer_.size()); }

 private:
  gl::Buffer buffer_;
  mutable int slot_ = 0;
};

}  // namespace mfem::sim::gpu
