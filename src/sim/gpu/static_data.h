#pragma once
// The rest data of core::initPointData, uploaded once per precompute as texture buffers for the
// passes (formats and units in shaders/common/layout.glsl; all float32 / uint32):
//   neighbours      RGBA32UI, #pairs:  (bits of d_ij.xyz 1/m, j)       forward CSR
//   neighbourOffset R32UI,    #N + 1
//   reverse         RGBA32UI, #pairs:  (bits of d_kp.xyz 1/m, k)       reverse CSR (k's vector d_kp)
//   reverseOffset   R32UI,    #N + 1
//   selfVectorVolume          RGBA32F,  #N:      (d_i.xyz 1/m, volume m^3)
//   restPositionMass          RGBA32F,  #N:      (rest position m, mass kg)
//   supportFixed          RGBA32F,  #N:      (support h_i m, fixed 0/1, 0, 0)
//   stiffnessRows         RGBA32F,  #N:      (weight m^2, row scale, guard r_i, 0) (core::stiffnessRows)
//   rest            RGBA32F,  #N:      (rest position m, 0): the source of reset and of fixed points
//   tetCorners      RGBA32UI, #T:      the render tets' corner indices (the folded-mesh meter, TET)
// and, only while the tet stabilisation is on (TetData, uploadTetData):
//   gradientVolume  RGBA32F,  4 #T:    texel 4t+a = (rest gradient g_a 1/m, V_t m^3)
//   pointTetOffset  R32UI,    #N + 1   point -> tet CSR
//   pointTets       R32UI,    4 #T:    4 t + a for every corner a of tet t at the point, sorted
//   pairOffset      R32UI,    #N + 1   point -> tet pair CSR (PointData::tetPairOffset)
//   pairs           R32UI,    #tet pairs: q
//   pairData        RGBA32F,  2 #tet pairs: (a_pq m^2, w_pq m^3), (c_pq m^2, b_pq m)
//   shellOffset     R32UI,    #S + 1   shell point -> stencil CSR (core/shell_penalty.h)
//   shellStencilPoint R32UI,  #entries: q
//   shellStencil    RGBA32F,  #entries: (y = (X_q - X_i) / h_i, W_e m)
//   shellInverse    RGBA32F,  60 #S:   A_r^-1 (30 texels, row a in 3a .. 3a + 2, m^-1), then M_r = A_r^-1 + A_r^-1 R_r A_r^-1 (30)
//   shellGatherOffset R32UI,  #N + 1   point -> shell gather CSR
//   shellGather     RG32UI,   #entries: (stencil entry e, shell point r)
// Needs a current GL 4.5 context.
#include "gl/handles.h"
#include "sim/core/precompute.h"

#include <cstddef>
#include <cstdint>
#include <vector>

namespace mfem::sim::gpu {

struct TextureBuffer {
  gl::Buffer buffer;
  gl::Texture view;
};

struct StaticData {
  TextureBuffer neighbours, neighbourOffset, reverse, reverseOffset, selfVectorVolume, restPositionMass, supportFixed,
      stiffnessRows, tetCorners;
  gl::Buffer rest;
  std::size_t bytes = 0;  // total GPU storage of the above
  double largestRow = 0.0;  // core::StiffnessRows::largest of the stiffness rows uploaded (host side)
};

struct TetData {
  TextureBuffer gradientVolume, pointTetOffset, pointTets, pairOffset, pairs, pairData;
  TextureBuffer shellOffset, shellStencilPoint, shellStencil, shellInverse, shellGatherOffset, shellGather;
  std::size_t bytes = 0;  // total GPU storage of the above
};

// fixed: #N flags (1 = fixed), as from core::fixedPoints(). Throws std::invalid_argument on a size mismatch
// or more pairs than GL_MAX_TEXTURE_BUFFER_SIZE texels.
StaticData uploadStaticData(const core::PointData& data, const std::vector<std::uint8_t>& fixed);

// data's render tets (PointData::tets, tetVolume, tetGradient, pointTetOffset, pointTets, the tet
// pairs, the shell penalty's arrays). Throws std::invalid_argument for more than
// GL_MAX_TEXTURE_BUFFER_SIZE texels (4 #T, 2 #tet pairs or 60 #S).
TetData uploadTetData(const core::PointData& data);

// Updates restPositionMass's masses, supportFixed's fixed flags and the stiffness rows in place
// (density or fixed-set change, same mesh).
void updateMassAndFixed(StaticData& gpu, const core::PointData& data, const std::vector<std::uint8_t>& fixed);

}  // namespace mfem::sim::gpu
