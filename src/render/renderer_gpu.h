#pragma once
// Private to the renderer: the GL objects one Renderer owns (one struct per pass group) and the
// texture-unit / binding numbers its shaders declare (shaders/render/render_units.glsl; the two
// are checked against each other by tests/render/render_layout_test.cpp).
#include "gl/handles.h"
#include "gl/status_readback.h"
#include "render/transfer_function.h"

#include <glm/glm.hpp>

#include <array>
#include <optional>
#include <vector>

namespace mfem::render {

namespace unit {  // texture units: MFEM_RENDER_UNIT_* of render_units.glsl
constexpr GLuint kPosition = 0, kScalar = 1, kTets = 2, kTransfer = 3, kHaptTable = 4, kDistance = 5, kPick = 6;
}
constexpr GLuint kKeysBinding = 0;  // MFEM_RENDER_SSBO_KEYS: depth_keys.comp writes the sort keys here
constexpr GLuint kRangeBinding = 1;     // MFEM_RENDER_SSBO_RANGE: scalar_range.comp's {low, high} bits
constexpr GLuint kRangeUniformBlock = 0;  // MFEM_RENDER_UBO_RANGE: the same buffer, read by the draws
constexpr int kPsiTableSize = 128;    // psiGammaTable, from which haptTable takes psi
constexpr int kHaptTableSlices = 32;  // chord slices of haptTable (256 x 256 x 32 RGBA32F, 32 MiB)

struct TimerSlot {
  gl::Query keys{GL_TIME_ELAPSED}, sort{GL_TIME_ELAPSED}, draw{GL_TIME_ELAPSED};
  bool pending = false;
  bool volume = false;     // keys and sort were measured too
  std::size_t frame = 0;   // which draw() issued the queries
};

struct ProgramWithCamera {
  gl::Program program;
  GLint view = -1, projection = -1, scalarRange = -1, scalarLayout = -1, opacityScale = -1, colour = -1, pointSize = -1;
  GLint tetCount = -1, perspective = -1, rayFromPixel = -1, lighting = -1, flatSpan = -1, autoRange = -1, count = -1;
  void locate();
};

struct Renderer::Gpu {
  gl::Buffer tets, datasetScalar, distanceScalar, faces, edges;
  gl::Texture tetsView, datasetView, distanceView;
  gl::Texture positionView{GL_TEXTURE_BUFFER}, simulationView{GL_TEXTURE_BUFFER};
  gl::Texture transfer{GL_TEXTURE_1D}, haptTable{GL_TEXTURE_3D};
  // The transfer function both were last filled from (the table is rebuilt only when it changes).
  std::optional<std::array<glm::vec4, TransferFunction::kSize>> tableTransfer;
  std::vector<glm::vec4> tableStaging;  // the table's CPU build, kept so that a rebuild reuses its pages
  gl::VertexArray orderVao, facesVao, edgesVao, emptyVao;
  ProgramWithCamera keys, range, fill, surface, overlay, wireframe, points;
  std::array<ProgramWithCamera, 2> volume, litVolume;  // [camera.perspective]: MFEM_HAPT_PERSPECTIVE or not
  gl::Buffer rangeBits{16, nullptr};  // uvec4 (low, high, 0, 0) order-preserving float bits
  gl::StatusReadback rangeReadback{2, "render.rangeReadback"};
  // Which scalar (buffer name, stride, offset) the range in flight and the one drawn belong to: a
  // range measured on another scalar is not shown.
  glm::uvec3 rangeSource{0}, currentRangeSource{0};
  GLsizei faceIndexCount = 0, edgeIndexCount = 0;
  std::array<TimerSlot, 4> timers;
  std::size_t frame = 0;
};

// Fills gpu.transfer and gpu.haptTable from `transfer` when it differs from what they hold
// (renderer.cpp).
void uploadTransfer(Renderer::Gpu& gpu, const TransferFunction& transfer);

}  // namespace mfem::render
