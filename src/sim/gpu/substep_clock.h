#pragma once
// SubstepClock: the automatic substep rule re-applied inside a frame, on the GPU, with no readback
// (docs/DESIGN.md section 3). The frame's plan comes from a stiffening a frame or two old (the
// watchdog's); a hard pull on a soft body can stiffen it past that plan within the frame. So under
// the automatic rule (settings.substeps == 0) every substep's STRAIN atomicMax-es the guard's
// stiffening of every point (core::guardStiffening: r_i times the stretchStiffening of its own
// stretch) into the clock buffer, and clock.comp (one invocation, after STRAIN and the
// stabilisation passes) turns it into that substep's
//   dt = min(plan.dt, the frame's last substep dt, sim::inFrameStableDt at that stiffening, frame time left),
// which FORCE reads instead of its dt uniform; it clears the stiffening for the next substep. Within
// a frame the step never lengthens again, as the CPU's re-split never splits coarser. The
// frame still runs plan.count substeps: when they had to be shorter it simulates less than its time
// (slow motion for that frame) but takes no unstable step, and the next plan follows the stretch.
#include "gl/handles.h"
#include "gl/shader.h"
#include "sim/core/settings.h"
#include "sim/core/step_policy.h"

#include <cstddef>

namespace mfem::sim::gpu {

class SubstepClock {
 public:
  // Throws std::runtime_error when vertex shaders have no storage blocks (STRAIN and FORCE use one),
  // gl::ShaderError when clock.comp does not build.
  SubstepClock();

  // Starts a frame of plan.count substeps of at most plan.dt under the step policy's guard
  // (StepPolicy::guard): writes (glNamedBufferSubData) stiffening 0, dt plan.dt, elapsed 0, fraction 1,
  // and sets the guard's uniforms. Called for every frame; FORCE only reads the clock when told to
  // (ForcePass::run).
  void beginFrame(const SubstepPlan& plan, const InFrameGuard& guard) const;
  // After STRAIN (and the stabilisation): this substep's dt from the stiffening STRAIN measured.
  void tick() const;

  // std430 {uint stiffeningBits; float dt; float elapsed; float fraction} (shaders/common/substep_clock.glsl).
  const gl::Buffer& buffer() const { return buffer_; }
  static constexpr std::size_t kFractionOffset = 12;  // bytes: the simulated fraction of the frame's time
  std::size_t bytes() const { return std::size_t(buffer_.size()); }

 private:
  gl::Program program_;
  gl::Buffer buffer_;
  struct Uniforms {  // clock.comp's locations, looked up once
    GLint planDt, frameTime, geometric, restOmegaSquared, dragOmegaSquared, damping,
        spectralSafety, cflSafety, minSpacing, pWaveSpeed;
  } uniforms_;
};

}  // namespace mfem::sim::gpu
