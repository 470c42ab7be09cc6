#include "bench/render_timing.h"

#include "mesh/shared_data.h"
#include "render/mesh_features.h"

#include <chrono>

namespace mfem::bench {

RenderAverages timeRenderFrames(render::Renderer& renderer, const render::Camera& camera, const gl::Buffer& positions,
                    const render::RenderSettings& settings, int frames) {
  RenderAverages sum;
  for (int f = -3; f < frames; ++f) {  // 3 warm-up frames
    renderer.setStageSync(false);
    const auto start = std::chrono::steady_clock::now();
    renderer.draw(camera, positions, settings);
    glFinish();  // benchmark only: wait so the queries of this frame are ready
    const auto stop = std::chrono::steady_clock::now();
    renderer.collectTimings();
    const render::FrameTimings gpu = renderer.timings();
    renderer.setStageSync(true);
    renderer.draw(camera, positions, settings);
    const render::FrameTimings synced = renderer.timings();
    if (f < 0) continue;
    sum.keys += gpu.keysMs / frames;
    sum.sort += gpu.sortMs / frames;
    sum.draw += gpu.drawMs / frames;
    sum.wallKeys += synced.wallKeysMs / frames;
    sum.wallSort += synced.wallSortMs / frames;
    sum.wallDraw += synced.wallDrawMs / frames;
    sum.cpuDraw += synced.cpuDrawMs / frames;
    sum.wall += std::chrono::duration<double, std::milli>(stop - start).count() / frames;
  }
  renderer.setStageSync(false);
  return sum;
}

std::vector<std::pair<const char*, std::filesystem::path>> renderDatasets() {
  return {{"liver", std::filesystem::path(MFEM_DATA_DIR) / "liver.tet"},
          {"spx", mesh::sharedDataDir() / "spx/spx.vtk"},
          {"raptor", mesh::sharedDataDir() / "raptor/raptorTetra_19409.vtu"}};
}

VolumeAndFill timeRestMesh(const mesh::TetMesh& m, int size, int frames) {
  render::Renderer renderer(m);
  const std::vector<glm::vec4> rest = render::restPositions4(m);
  const gl::Buffer positions(GLsizeiptr(rest.size() * sizeof(glm::vec4)), rest.data(), 0);
  const auto [lo, hi] = render::restBounds(m);
  const render::Camera camera = render::fitToBounds(lo, hi, {0.4f, -0.3f, -1}, {size, size});
  render::RenderSettings settings;
  settings.opacityScale = 6.0f / glm::length(hi - lo);
  VolumeAndFill r;
  r.volume = timeRenderFrames(renderer, camera, positions, settings, frames);
  settings.mode = render::Mode::FillOnly;
  r.fill = timeRenderFrames(renderer, camera, positions, settings, frames);
  return r;
}

}  // namespace mfem::bench
