// meshless-bench render: GPU milliseconds per frame of the HAPT renderer at 1024 x 1024 (keys,
// sort, draw, total from GL_TIME_ELAPSED queries; this benchmark waits for them), the same scene
// drawn with a trivial constant-colour fragment shader, and the wall time per frame.
#include "bench/registry.h"
#include "bench/render_timing.h"

#include "gl/debug.h"
#include "gl/headless_context.h"
#include "mesh/load_mesh.h"
#include "mesh/shared_data.h"
#include "render/mesh_features.h"
#include "render/offscreen.h"
#include "render/renderer.h"

#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <string>

namespace {

using namespace mfem;
namespace fs = std::filesystem;

int benchRender(const std::vector<std::string>& args) {
  int size = 1024, frames = 20;
  for (std::size_t i = 0; i + 1 < args.size(); i += 2) {
    if (args[i] == "--size") size = std::stoi(args[i + 1]);
    else if (args[i] == "--frames") frames = std::stoi(args[i + 1]);
    else return std::fprintf(stderr, "render: unknown option %s (use --size N --frames N)\n", args[i].c_str()), 2;
  }
  gl::HeadlessContext context(16, 16);
  render::OffscreenTarget target(size, size);
  std::printf("GL: %s\n\n", gl::describeContext().c_str());
  std::printf("| mesh | points | tets | keys ms | sort ms | draw ms | total ms | fill-shader draw ms | "
              "wall: keys / sort / draw ms | wall: fill draw ms | wall ms/frame | cpu: draw / fill ms |\n");
  std::printf("|---|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|\n");
  for (const auto& [name, file] : bench::renderDatasets()) {
    if (!fs::exists(file)) {
      std::printf("| %s | skipped: %s not found | | | | | | | | | | |\n", name, file.string().c_str());
      continue;
    }
    const mesh::TetMesh m = mesh::loadMesh(file);
    target.bind();
    const auto [volume, fill] = bench::timeRestMesh(m, size, frames);
    std::printf("| %s | %zu | %zu | %.2f | %.2f | %.2f | %.2f | %.2f | %.2f / %.2f / %.2f | %.2f | %.2f | %.2f / %.2f |\n", name,
                m.position.size(), m.tets.size(), volume.keys, volume.sort, volume.draw,
                volume.keys + volume.sort + volume.draw, fill.draw, volume.wallKeys, volume.wallSort,
                volume.wallDraw, fill.wallDraw, volume.wall, volume.cpuDraw, fill.cpuDraw);
  }
  std::printf("\n%d x %d, mean of %d frames after 3 warm-up frames. Columns 4-8: GL_TIME_ELAPSED; wall: CPU "
              "time with glFinish around each stage (on llvmpipe the queries misattribute the geometry stage, "
              "which runs inside glDrawArrays). fill-shader: same keys, sort and geometry, constant-colour "
              "fragment; cpu: process CPU time (all threads) of the draw stage, less sensitive to other processes.\n", size, size, frames);
  return 0;
}

const bool registered = mfem::bench::add("render", "HAPT ms/frame (keys, sort, draw) at 1024^2 for liver, spx, raptor", &benchRender);

}  // namespace
