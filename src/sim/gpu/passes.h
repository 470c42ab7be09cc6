#pragma once
// The two transform-feedback passes of one substep (docs/DESIGN.md section 3) and the ping-pong point
// state they read and write. Each run() binds everything it needs (program, VAO, transform
// feedback object, texture units, GL_RASTERIZER_DISCARD) and leaves rasterizer discard off; the
// caller's framebuffer stays bound (a complete FBO must be bound for any draw).
#include "gl/handles.h"
#include "gl/shader.h"
#include "sim/gpu/static_data.h"
#include "sim/settings.h"

#include <cstddef>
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
// scalar_0 = strain energy density J/m^3, scalar_1 = von Mises of S Pa, scalar_2 = det F.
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

// The #define prologue of the settings' variant: MFEM_KERNEL_*, and MFEM_FIXED / MFEM_DRAG /
// MFEM_FLOOR / MFEM_SPHERE only when the scene has fixed points, drag, a floor, a sphere.
std::vector<gl::Define> variantDefines(const Settings& settings, bool anyFixed);

class StrainPass {
 public:
  StrainPass();  // throws gl::ShaderError
  // G from the positions of `read`; writes every texel of `out`.
  void run(const PointState& read, const StaticData& data, const ForceMatrices& out, GLsizei count,
           const Material& material) const;

 private:
  gl::Program program_;
  GLint lambda_ = -1, mu_ = -1, kv_ = -1;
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
  // is active it first dispatches drag_centroid.comp (same variant) on `read`.
  void run(const PointState& read, const PointState& write, const StaticData& data, const ForceMatrices& G,
           const DragInput& drag, GLsizei count, double dt, const Settings& settings) const;

 private:
  void setUniforms(const DragInput& drag, double dt, const Settings& settings) const;
  void updateDragCentroid(const PointState& read, const StaticData& data, const DragInput& drag) const;
  gl::Program program_;
  gl::Program centroid_;  // drag_centroid.comp, only in the MFEM_DRAG variant
  GLint dt_, gravity_, damping_, dragActive_, dragOrigin_, dragDirection_, dragStiffness_;
  GLint floorY_, floorFriction_, sphereCenter_, sphereRadius_;
};

}  // namespace mfem::sim::gpu
