#pragma once
// The two transform-feedback passes of one substep (docs/DESIGN.md section 3) and the ping-pong point
// state they read and write. Each run() binds everything it needs (program, VAO, transform
// feedback object, texture units, GL_RASTERIZER_DISCARD) and leaves rasterizer discard off; the
// caller's framebuffer stays bound (a complete FBO must be bound for any draw).
#include "gl/handles.h"
#include "gl/shader.h"
#include "sim/gpu/static_data.h"
#include "sim/gpu/substep_clock.h"
#include "sim/core/settings.h"

#include <cstddef>
#include <string>
#include <vector>

namespace mfem::sim::gpu {

// One ping-pong set: #N points, vec4 per point (xyz, w = 0), float32.
struct PointState {
  gl::Buffer position;             // x, world m
  gl::Buffer velocity;             // v, m/s
  gl::Texture positionView;        // RGBA32F views of the two buffers
  gl::Texture velocityView;
  gl::VertexArray vao;             // reads this set: location 0 position, 1 velocity
  gl::TransformFeedback capture;   // writes this set: binding 0 position, 1 velocity
};
PointState makePointState(std::size_t count, const char* name);  // "ping" / "pong" labels

// The force matrices G, 3 x vec4 per point (48 bytes): texel 3i+c = (column c of G_i, scalar_c),
// scalar_0 = strain energy density J/m^3, scalar_1 = von Mises of the model's stress Pa, scalar_2 = det F.
// The float index of point i's `which` within the buffer is i * kForceMatrixFloats + scalarFloat(which).
inline constexpr int kForceMatrixFloats = 12;
constexpr int scalarFloat(PointScalar which) {
  return which == PointScalar::StrainEnergy ? 3 : which == PointScalar::VonMises ? 7 : 11;
}
struct ForceMatrices {
  TextureBuffer storage;          // RGBA32F view, 3 #N texels
  gl::TransformFeedback capture;  // binding 0 = storage.buffer
};
ForceMatrices makeForceMatrices(std::size_t count);

// A texture buffer of `count` RGBA32F texels (uninitialised), labelled.
TextureBuffer makeVec4TextureBuffer(std::size_t count, const std::string& label);

// One capture draw: `count` GL_POINTS of `program` from `vao` (an empty one for attribute-less
// passes) into `tf`, with GL_RASTERIZER_DISCARD on during the draw only.
void runCapture(const gl::Program& program, const gl::VertexArray& vao, const gl::TransformFeedback& tf,
                GLsizei count);

// The #define prologue of the settings' variant: MFEM_KERNEL_*, and MFEM_FIXED / MFEM_DRAG /
// MFEM_FLOOR / MFEM_SPHERE / MFEM_STABILIZE only when the scene has fixed points, drag, a floor, a
// sphere, the tet stabilisation (core::stabilizationModulus > 0).
std::vector<gl::Define> variantDefines(const Settings& settings, bool anyFixed);

class StrainPass {
 public:
  // stabilized: the MFEM_STABILIZE variant, which also captures F_i (3 x vec4 per point) into the
  // capture object's binding 1. model: the stress model, compiled in as MFEM_MATERIAL_MODEL = int(model)
  // (elasticity.glsl's kModel*). Throws gl::ShaderError.
  // shellFit (stabilised only): the MFEM_SHELL_FIT_IN_STRAIN variant, which also runs pass SHELL_FIT's
  // fits and writes their predictions (the caller binds the shell data and the prediction SSBO,
  // Stabilization::bindShellFit).
  explicit StrainPass(bool stabilized = false, MaterialModel model = MaterialModel::StVK, bool shellFit = false);
  bool stabilized() const { return stabilized_; }
  bool shellFit() const { return shellFit_; }
  MaterialModel model() const { return model_; }
  // G (and F) from the positions of `read`; writes every texel of capture's binding 0 (a
  // ForceMatrices layout) and, stabilised, of binding 1. clock: the substep clock (substep_clock.h),
  // whose slot then also gets the guard's stiffening; null when the clock is off.
  void run(const PointState& read, const StaticData& data, const gl::TransformFeedback& capture, GLsizei count,
           const Material& material, const SubstepClock* clock = nullptr) const;
  // The clock's rule for a frame (once per frame, before its clocked substeps): the per-point
  // stiffening above which STRAIN asks for the rows' rise (StepPolicy::inFrameStiffeningLimit) and
  // the rise's scale (StepPolicy::rowRiseScale).
  void setClockRule(const SubstepClock& clock, double rowsAbove, double riseScale) const {
    clock.setStrainRule(program_, clockUniforms_, rowsAbove, riseScale);
  }

 private:
  bool stabilized_;
  MaterialModel model_;
  bool shellFit_;
  gl::Program program_;
  GLint lambda_ = -1, mu_ = -1, kv_ = -1, clocked_ = -1, clockSlot_ = -1;
  SubstepClock::StrainUniforms clockUniforms_;
};

// The drag input of FORCE: the pick record (a texture-buffer view of Picker's record) and the ray.
struct DragInput {
  const gl::Texture* pick = nullptr;   // the pick record's view (picker.h)
  const gl::Buffer* record = nullptr;  // the record itself, for drag_centroid.comp (required when active)
  bool active = false;
  glm::vec3 origin{0.0f}, direction{0.0f};
};

class ForcePass {
 public:
  ForcePass(const Settings& settings, bool anyFixed);  // compiles the variant; throws gl::ShaderError
  // One kick-drift substep of dt seconds from `read` into every element of `write`. While a drag
  // is active it first dispatches drag_centroid.comp (same variant) on `read`. tetForce: the tet
  // forces h_p (RGBA32F, #N) of pass STABILIZE, required by the MFEM_STABILIZE variant, else null.
  // clock: the substep clock (substep_clock.h), whose step then replaces `dt` and which vertex 0
  // advances; null: `dt`.
  void run(const PointState& read, const PointState& write, const StaticData& data, const ForceMatrices& G,
           const gl::Texture* tetForce, const DragInput& drag, GLsizei count, double dt,
           const Settings& settings, const SubstepClock* clock = nullptr) const;
  // The clock's rule for a frame of `plan` (once per frame, before its clocked substeps).
  void setClockRule(const SubstepPlan& plan, const InFrameGuard& guard) const {
    SubstepClock::setRule(program_, clockUniforms_, plan, guard);
  }

 private:
  void setUniforms(const DragInput& drag, double dt, const Settings& settings) const;
  void updateDragCentroid(const PointState& read, const StaticData& data, const DragInput& drag) const;
  gl::Program program_;
  gl::Program centroid_;  // drag_centroid.comp, only in the MFEM_DRAG variant
  GLint dt_, clocked_, gravity_, damping_, dragActive_, dragOrigin_, dragDirection_, dragStiffness_;
  GLint floorY_, floorFriction_, sphereCenter_, sphereRadius_;
  SubstepClock::RuleUniforms clockUniforms_;
};

}  // namespace mfem::sim::gpu
