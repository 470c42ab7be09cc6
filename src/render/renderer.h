#pragma once
// Renderer: HAPT volume rendering (Maximo, Marroquim, Farias 2010, after Shirley-Tuchman 1990) of
// a tet mesh whose current vertex positions live in a GPU buffer, plus inspection modes. Every
// frame runs on the GPU with no readback (docs/DESIGN.md section 4):
//   keys   per tet, the eye-space z of its deformed centroid (compute, render/depth_keys.comp);
//   sort   stable GPU radix sort of (key, tet id) -> draw order, farthest first (RadixSort);
//   draw   one point per tet in that order; hapt.vert fetches the 4 vertices and scalars through
//          texture buffers, hapt.geom classifies the projection (class 1 / class 2, degenerate
//          cases fall into one of them) and emits the Shirley-Tuchman triangles with the thick
//          vertex's front/back eye-space points, hapt.frag integrates emission-absorption with
//          partial pre-integration (preintegration.h), blended premultiplied
//          (GL_ONE, GL_ONE_MINUS_SRC_ALPHA), no culling, no depth test or writes.
// Inputs:
//   positions: a gl::Buffer of #V vec4 (xyz world position, w ignored), e.g. the solver's current
//              set, or restPositions4(mesh) uploaded once for a static mesh;
//   simulation scalars (optional): a ScalarView into a gl::Buffer of floats, scalar i at float
//              index i * stride + offset (#V packed floats: stride 1, offset 0; or a view its
//              owner hands out, e.g. GpuSolver::scalarView), normalised with the caller's range.
// The target is whatever draw framebuffer is bound (it must be complete, with a depth attachment
// for Mode::Surface and Mode::VolumeSurface).
// Mode::VolumeSurface composes the faces after the volume (which writes no depth): a depth-only
// pass of the boundary faces (GL_LESS), then the faces again with GL_LEQUAL and premultiplied
// blending, so only the nearest face layer shows, over all of the volume behind it. That is exact
// for a translucent skin where the ray enters the mesh: no part of the mesh lies in front of it. The view must be rigid (camera.h); every vertex must lie in front of the near
// plane (tets with a vertex at clip w <= 0 are skipped, tets crossing the near plane are clipped).
#include "gl/handles.h"
#include "gl/strided_floats.h"
#include "mesh/tet_mesh.h"
#include "render/camera.h"
#include "render/radix_sort.h"
#include "render/transfer_function.h"

#include <glm/glm.hpp>

#include <array>
#include <memory>
#include <optional>

namespace mfem::render {

// VolumeSurface: Volume, then the nearest layer of boundary faces over it (overlayColour, below).
// FillOnly: HAPT geometry, constant colour (benchmark).
enum class Mode { Volume, Surface, Wireframe, Points, FillOnly, VolumeSurface };
enum class ScalarSource { Auto, Dataset, Simulation, Distance };
// Auto: the dataset's scalar if the mesh has one, else the simulation buffer if one is passed,
// else the normalised distance to the surface. An unavailable explicit choice falls back likewise.

// Per-vertex scalars inside a buffer of floats: scalar i is float i * stride + offset. The
// renderer reads it through an R32F texture-buffer view of the whole buffer (no copy).
using ScalarView = gl::StridedFloats;

// Gradient shading of the volume (Mode::Volume, Mode::VolumeSurface). Per tet the normal n is the
// gradient of the rendered scalar (constant: the scalar is linear over a tet); where the scalar
// spans at most flatSpan over the tet (a body of uniform scalar), the gradient of the
// distance-to-surface scalar (the inward surface normal); where that is flat too, n = l. The light
// is a headlight along the view axis (l = h = the eye's +z), so the factor is constant per tet and
// the segment integral stays exact: emitted colour C -> C (ambient + diffuse |n.l|) +
// specular |n.h|^shininess (white, added to the emission). Off: the unlit program, unchanged.
struct Lighting {
  bool enabled = false;
  float ambient = 0.3f, diffuse = 0.7f;  // ambient + diffuse = 1: a gradient along the view keeps C
  float specular = 0.15f;                // white highlight where n is along the view axis
  float shininess = 24.0f;
  float flatSpan = 1e-3f;                // normalised scalar span across a tet counted as flat
};

struct RenderSettings {
  Mode mode = Mode::Volume;
  TransferFunction transfer = preset(TransferPreset::Tissue);
  float opacityScale = 1.0f;  // extinction per world unit of length at transfer alpha 1 (1/m)
  glm::vec4 background{0, 0, 0, 0};  // premultiplied; the colour buffer is cleared to it
  bool clear = true;                  // clear colour (and depth) before drawing
  ScalarSource scalar = ScalarSource::Auto;
  glm::vec2 simulationRange{0, 1};    // simulation scalar value mapped to 0 and 1 (clamped)
  // Simulation scalar only: ignore simulationRange and map [min(0, low), high] of the values the GPU
  // finds this frame (a reduction pass before the draw, render/scalar_range.comp; no readback).
  bool autoRange = false;
  glm::vec4 lineColour{0.9f, 0.9f, 0.9f, 1.0f};  // wireframe (alpha-blended with its alpha)
  float pointSize = 3.0f;             // pixels
  Lighting lighting;                  // volume modes
  // Mode::VolumeSurface: rgb and opacity (straight alpha) of the boundary faces, shaded like Mode::Surface.
  glm::vec4 overlayColour{0.9f, 0.92f, 1.0f, 0.2f};
};

// GPU time of the last frame whose queries had completed (never waits for them), milliseconds.
// On llvmpipe the GL_TIME_ELAPSED intervals misattribute work (the geometry stage runs on the CPU
// inside glDrawArrays and shows up in the sort interval), so benchmarks also take `wall*Ms`.
struct FrameTimings {
  double keysMs = 0, sortMs = 0, drawMs = 0;
  bool valid = false;  // false until a frame's results arrived
  double totalMs() const { return keysMs + sortMs + drawMs; }
  // Only with Renderer::setStageSync(true): CPU wall time of each stage of the LAST frame, with
  // glFinish before and after each stage (a stall: benchmarks only).
  double wallKeysMs = 0, wallSortMs = 0, wallDrawMs = 0;
  // Only with stage sync: CPU time of this process (all threads, std::clock) in the draw stage. On
  // llvmpipe that is the work itself, less sensitive than wall time to other processes on the cores.
  double cpuDrawMs = 0;
};

class Renderer {
 public:
  // Uploads topology, the dataset scalar (normalised by its min/max), the distance-to-surface
  // scalar, boundary faces and edges. Throws std::invalid_argument for a mesh without tets or with
  // an index out of range; gl::ShaderError when a shader fails.
  explicit Renderer(const mesh::TetMesh& mesh);
  ~Renderer();
  Renderer(const Renderer&) = delete;
  Renderer& operator=(const Renderer&) = delete;

  // positions.size() must hold #V vec4 (std::invalid_argument otherwise); simulationScalars must
  // have a buffer, stride >= 1, 0 <= offset < stride and hold (#V - 1) * stride + offset + 1 floats
  // (std::invalid_argument otherwise; the packed overload is stride 1, offset 0). Sets viewport,
  // program, VAO, textures, blend and depth state.
  void draw(const Camera& camera, const gl::Buffer& positions, const RenderSettings& settings);
  void draw(const Camera& camera, const gl::Buffer& positions, const gl::Buffer& simulationScalars,
            const RenderSettings& settings);
  void draw(const Camera& camera, const gl::Buffer& positions, const ScalarView& simulationScalars,
            const RenderSettings& settings);

  // Timings of the newest completed frame; call collectTimings() (cheap, never waits) to poll,
  // draw() polls too. Queries of frames not yet finished are left alone.
  const FrameTimings& timings() const { return timings_; }
  void collectTimings();
  void setStageSync(bool on) { stageSync_ = on; }  // benchmarks only: see FrameTimings
  const RadixSort& sorter() const { return sorter_; }  // keys/order of the last frame (tests)
  std::size_t vertexCount() const { return vertexCount_; }
  std::size_t tetCount() const { return tetCount_; }
  bool hasDatasetScalar() const { return hasDatasetScalar_; }
  // The range autoRange mapped, as it arrives from the GPU (StatusReadback: a frame or a few
  // late, never waited for): (low, high) of the raw scalar; nothing before the first arrives or
  // when the last frames did not use autoRange. For a legend.
  std::optional<glm::vec2> shownRange() const { return shownRange_; }
  glm::vec2 datasetRange() const { return datasetRange_; }  // raw min, max of the dataset scalar
  double meanChord() const { return meanChord_; }  // of the rest mesh, m (render::meanChord)

  struct Gpu;  // the GL objects (renderer_gpu.h); not part of the contract

 private:
  void drawFrame(const Camera& camera, const gl::Buffer& positions, const ScalarView* simulation,
                 const RenderSettings& settings);
  void bindInputs(const gl::Buffer& positions, const ScalarView* simulation, const RenderSettings& settings);
  void computeKeys(const Camera& camera);
  void reduceRange();
  void collectRange();
  void drawTetrahedra(const Camera& camera, const RenderSettings& settings);
  void drawInspection(const Camera& camera, const RenderSettings& settings);
  void drawSurfaceOverlay(const Camera& camera, const RenderSettings& settings);

  std::size_t vertexCount_, tetCount_;
  bool hasDatasetScalar_;
  glm::vec2 datasetRange_{0, 1};
  double meanChord_ = 0.0;
  RadixSort sorter_;
  std::unique_ptr<Gpu> gpu_;
  FrameTimings timings_;
  std::optional<glm::vec2> shownRange_;
  bool stageSync_ = false;
};

}  // namespace mfem::render
