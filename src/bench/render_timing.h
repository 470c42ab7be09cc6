#pragma once
// Timing of the HAPT renderer's frames, shared by `meshless-bench render` and `meshless-bench gpu`:
// GL_TIME_ELAPSED per stage (keys, sort, draw), wall time per stage with glFinish around each, and
// the wall time of a whole frame. Benchmarks only: it waits for every query.
#include "render/renderer.h"

#include <filesystem>
#include <utility>
#include <vector>

namespace mfem::bench {

struct RenderAverages {
  double keys = 0, sort = 0, draw = 0;              // GL_TIME_ELAPSED, ms
  double wallKeys = 0, wallSort = 0, wallDraw = 0;  // glFinish around each stage, ms
  double cpuDraw = 0;                               // process CPU time of the draw stage, ms
  double wall = 0;                                  // whole frame with one glFinish, no stage sync, ms
  double total() const { return keys + sort + draw; }
};

// Mean of `frames` frames after 3 warm-up frames, into the bound framebuffer.
RenderAverages timeRenderFrames(render::Renderer& renderer, const render::Camera& camera, const gl::Buffer& positions,
                                const render::RenderSettings& settings, int frames);

// The render benchmarks' meshes: the bundled liver, spx and the raptor (shared data), by name.
std::vector<std::pair<const char*, std::filesystem::path>> renderDatasets();

// HAPT and the constant-colour fill draw of `mesh` at rest, into the bound size x size framebuffer,
// camera fitted to the rest bounds, opacity 6 / diagonal.
struct VolumeAndFill {
  RenderAverages volume, fill;
};
VolumeAndFill timeRestMesh(const mesh::TetMesh& mesh, int size, int frames);

}  // namespace mfem::bench
