#pragma once
// The tet stabilisation on the GPU (docs/DESIGN.md sections 2-3), the twin of
// core::stabilizationForces (and, for the energy, core::tetDifference and
// core::stabilizationResponse): its tet data, buffers and passes. While
// core::stabilizationModulus(material, data) > 0 a substep is
//   STRAIN    (G -> strainForceMatrices, F -> gradient; capture strainCapture())
//   SHELL_FIT a compute pass, one invocation per shell point r (only when the body has any,
//             core/shell_penalty.h): its fit, then each stencil entry's prediction z_e -> shellPrediction;
//             on a body with few shell points (ShellFit::Auto: at most 1 in kShellFitInStrainShare
//             of its points) the same fits run inside STRAIN instead, and no dispatch runs
//   STABILIZE one vertex per point, over its tet pairs: G' = G + k/4 sum_{t at p} VD_t -> the
//             solver's ForceMatrices, and the tet force h_p = -k sum_{t at p} VD_t g_{t,p} plus the
//             shell force (over p's shell gather list) -> tetForce
//   FORCE     (MFEM_STABILIZE) gathers G' and adds h_p.
// The pair form has no energy; addEnergy() adds each point's share of it to the energy density when
// it is asked for (once per drawn frame at most): TET (one vertex per tet, VD_t = V_t (F_t - Fbar_t))
// then STABILIZE_ENERGY, which rewrites G' and h with the share in g0.w.
// Needs a current GL 4.5 context for its whole life.
#include "gl/handles.h"
#include "sim/core/precompute.h"
#include "sim/gpu/passes.h"
#include "sim/gpu/static_data.h"

#include <cstddef>

namespace mfem::sim::gpu {

// Where the shell penalty's fits run: Auto chooses InStrain when the body's shell points are at most
// 1 / kShellFitInStrainShare of its points (and vertex shaders have the two storage blocks that
// variant writes), else Pass (SHELL_FIT). On llvmpipe a dispatch costs about
// 0.1 ms a substep whatever its size (the liver's 8 shell points: 0.95 -> 0.85 ms a stabilised
// substep without it), while fits inside STRAIN run on the vertex stage's one thread (the raptor's
// 2,104 shell points: 12 % slower that way); on a GPU a warp of 32 then carries about one fit.
enum class ShellFit { Auto, Pass, InStrain };
inline constexpr std::size_t kShellFitInStrainShare = 32;

class Stabilization {
 public:
  // Uploads data's tets (uploadTetData) and makes the buffers for #N = data.size() points and #T
  // tets. `out` is where STABILIZE writes G' (the solver's force matrices, which FORCE, the renderer
  // and the readbacks read); it must outlive this object. Throws gl::ShaderError, or
  // std::invalid_argument when 4 #T exceeds GL_MAX_TEXTURE_BUFFER_SIZE.
  Stabilization(const core::PointData& data, const ForceMatrices& out, ShellFit fit = ShellFit::Auto);
  // Whether STRAIN runs the shell fits (its MFEM_SHELL_FIT_IN_STRAIN variant); false without shell points.
  bool shellFitInStrain() const { return fitInStrain_; }
  // Binds the shell data and the prediction SSBO (what SHELL_FIT or that STRAIN variant reads and writes).
  void bindShellFit() const;

  // STRAIN's capture while stabilised: binding 0 = G (3 #N texels), binding 1 = F (3 #N texels).
  const gl::TransformFeedback& strainCapture() const { return strainCapture_; }
  // STABILIZE, after STRAIN has filled strainCapture() (it reads only STRAIN's records, which carry
  // each point's u beside its F); k = core::stabilizationModulus(material, data) in Pa.
  void run(double k) const;
  std::size_t shellPoints() const { return std::size_t(shellPoints_); }
  // TET then STABILIZE_ENERGY: the energy density in `out`'s g0.w gains each point's share of the
  // stabilisation energy, from STRAIN's (F, u) records, which must still be in place (no substep
  // since).
  void addEnergy(const StaticData& data, double k) const;
  // h_p of the last run: RGBA32F, #N texels (h N, 0), for FORCE.
  const gl::Texture& tetForce() const { return tetForce_.view; }

  std::size_t bytes() const;  // GPU storage owned (tet data and the five buffers)
  void poison() const;        // fills every output buffer with NaN (test hook)

 private:
  void bindShell() const;  // the shell penalty's texture units

  TetData tets_;
  GLsizei points_ = 0, tetCount_ = 0;
  TextureBuffer strainForceMatrices_;  // STRAIN's G, 3 #N texels in the ForceMatrices layout
  TextureBuffer gradient_;             // F_i, 3 #N texels (columns, w = u_i's components)
  TextureBuffer tetDifference_;        // VD_t, 3 #T texels (columns, w 0)
  TextureBuffer tetForce_;             // h_p, #N texels
  GLsizei shellPoints_ = 0;
  bool fitInStrain_ = false;
  TextureBuffer shellPrediction_;      // (z_e, 0), #entries texels (core::shellPredictions), also SHELL_FIT's SSBO
  gl::TransformFeedback strainCapture_, tetCapture_, stabilizeCapture_;
  gl::VertexArray noAttributes_;       // TET and STABILIZE read everything through texture buffers
  gl::Program stabilizePass_, tetPass_, energyPass_, shellPass_;
  GLint shellCount_ = -1;
  GLint stiffness_ = -1, energyStiffness_ = -1;
};

}  // namespace mfem::sim::gpu
