#pragma once
// SubstepClock: the automatic substep rule re-applied inside a frame, on the GPU, with no readback
// (docs/DESIGN.md section 3). The frame's plan comes from a stiffening a frame or two old (the
// watchdog's); a hard pull on a soft body can stiffen it past that plan within the frame. So under
// the automatic rule (settings.substeps == 0) every substep's STRAIN atomicMax-es the guard's
// per-point stiffening (core::guardStiffening: r_i times the stretchStiffening of its own stretch)
// into the clock buffer and keeps each point's stretch and its stiffening at the stretch one more
// substep would reach (sim::guardStretch) there; where the per-point bound would shorten the step,
// STRAIN asks for the rows' rise of those stiffenings (core::rowRiseStiffening, an indirect dispatch
// that runs 0 groups otherwise, gatherRows), and FORCE turns the lower of the two into that substep's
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
#include "sim/gpu/static_data.h"

#include <cstddef>

namespace mfem::sim::gpu {

class SubstepClock {
 public:
  // For a body of `points` sample points. Throws std::runtime_error when vertex shaders have no
  // storage blocks (STRAIN and FORCE use one), gl::ShaderError when the rows' gather does not build.
  explicit SubstepClock(std::size_t points);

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
  // STRAIN's clock uniforms: the per-point stiffening above which it asks for the rows' rise
  // (StepPolicy::inFrameStiffeningLimit at the plan's dt, set once per frame) and the gather's size;
  // riseScale (StepPolicy::rowRiseScale) goes to the gather. A riseScale that is not finite (the
  // geometric rule) never asks: the guard keeps its per-point bound.
  struct StrainUniforms {
    GLint rowsAbove = -1, rowsGroups = -1;
    static StrainUniforms of(const gl::Program& program);
  };
  void setStrainRule(const gl::Program& program, const StrainUniforms& u, double rowsAbove, double riseScale) const;
  // After STRAIN: the rows' rise of this slot (row_stiffening.comp's MFEM_GUARD_ROWS variant, an
  // indirect dispatch of the command STRAIN wrote: no work group unless it asked).
  void gatherRows(const StaticData& data) const;
  // A state that did not come from the last substep (reset, setState, a watchdog restore): the next
  // STRAIN measures no growth of any point's stretch (sim::guardStretch).
  void forgetStretch() const;
  // Between STRAIN (and the stabilisation) and FORCE: orders STRAIN's atomics before FORCE's reads.
  void beforeForce() const;
  // After FORCE: orders its vertex 0's writes before the next STRAIN and moves to the other slot.
  void afterForce() const;

  // std430 {uint stiffeningBits[2]; float dt[2]; float elapsed[2]; float fraction; uint padding;
  // uint rowsBits[2]; uint rowsDispatch[6]; vec2 guardPoint[#N]} (substep_clock.glsl).
  const gl::Buffer& buffer() const { return buffer_; }
  static constexpr std::size_t kFractionOffset = 24;  // bytes: the simulated fraction of the frame's time
  static constexpr std::size_t kRowsDispatchOffset = 40;  // bytes: slot s's command at + 12 s
  static constexpr std::size_t kGuardPointOffset = 64;    // bytes: the per-point records
  std::size_t bytes() const { return std::size_t(buffer_.size()); }

 private:
  gl::Buffer buffer_;
  gl::Program rows_;
  GLint rowsSlot_ = -1, rowsCount_ = -1, rowsRiseScale_ = -1;
  std::size_t points_ = 0;
  mutable int slot_ = 0;
};

}  // namespace mfem::sim::gpu
