#include "bench/render_timing.h"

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
    sum.wall += std::chrono::duration<double, std::milli>(stop - start).count() / frames;
  }
  renderer.setStageSync(false);
  return sum;
}

}  // namespace mfem::bench
