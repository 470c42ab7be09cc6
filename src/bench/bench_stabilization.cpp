// meshless-bench stabilization [--scenes liver,spx-drop,beam,raptor] [--repeats N]: what the tet
// stabilisation costs per substep (docs/DESIGN.md section 3, pass STABILIZE), per shipped scene and
// backend: ms per substep at c = 0 and at the scene's own c, the CPU reference on all threads and
// the GPU solver (wall clock, glFinish after each batch), each the fastest of N interleaved batches
// (default 3) so that a busy machine's noise shrinks, with the neighbour counts the cost follows (MLS
// pairs per point in STRAIN and FORCE against tet pairs per point in STABILIZE).
#include "app/paths.h"
#include "bench/registry.h"
#include "bench/report_common.h"
#include "bench/sim_timing.h"
#include "gl/debug.h"
#include "gl/headless_context.h"
#include "mesh/load_mesh.h"
#include "sim/core/precompute.h"
#include "sim/scene.h"

#include <algorithm>
#include <cstdio>
#include <limits>
#include <string>
#include <thread>
#include <vector>

namespace mfem::bench {
namespace {

int benchStabilization(const std::vector<std::string>& args) {
  std::vector<std::string> scenes{"liver", "spx-drop", "beam", "raptor"};
  int repeats = 3;
  for (std::size_t a = 0; a < args.size(); ++a) {
    const bool valued = a + 1 < args.size();
    if (valued && args[a] == "--scenes") scenes = report::splitCommas(args[++a]);
    else if (valued && args[a] == "--repeats") repeats = std::max(1, std::stoi(args[++a]));
    else {
      std::fprintf(stderr, "usage: meshless-bench stabilization [--scenes a,b] [--repeats N]\n");
      return 2;
    }
  }
  gl::HeadlessContext context;
  const unsigned threads = std::max(1u, std::thread::hardware_concurrency());
  std::printf("GL: %s\nCPU: %u hardware threads; fastest of %d interleaved batches\n\n", gl::describeContext().c_str(),
              threads, repeats);
  std::printf("| scene | points | MLS pairs / point | tet pairs / point | c | CPU ms c = 0 | CPU ms | CPU ratio | "
              "GPU ms c = 0 | GPU ms | GPU ratio |\n|---|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|\n");
  for (const std::string& name : scenes) {
    const sim::Scene scene = sim::loadScene(app::dataDir() / "scenes" / (name + ".json"));
    const mesh::TetMesh mesh = mesh::loadMesh(scene.mesh);
    sim::Settings stabilised = scene.settings, plain = scene.settings;
    plain.material.stabilization = 0.0;
    const sim::core::PointData d =
        sim::core::initPointData(mesh, scene.settings.kernel, scene.settings.support, scene.settings.material.density);
    const double n = double(d.size());
    constexpr double kInf = std::numeric_limits<double>::infinity();
    double cpu0 = kInf, cpu1 = kInf, gpu0 = kInf, gpu1 = kInf;
    for (int r = 0; r < repeats; ++r) {
      cpu0 = std::min(cpu0, cpuMsPerSubstep(mesh, plain, threads));
      cpu1 = std::min(cpu1, cpuMsPerSubstep(mesh, stabilised, threads));
      gpu0 = std::min(gpu0, gpuTiming(mesh, plain).wallMsPerSubstep);
      gpu1 = std::min(gpu1, gpuTiming(mesh, stabilised).wallMsPerSubstep);
    }
    std::printf("| %s | %zu | %.1f | %.1f | %s | %.3f | %.3f | %.2f | %.3f | %.3f | %.2f |\n", name.c_str(), d.size(),
                double(d.neighbours.size()) / n, double(d.tetPairs.size()) / n,
                report::num(scene.settings.material.stabilization).c_str(), cpu0, cpu1, cpu1 / cpu0, gpu0, gpu1,
                gpu1 / gpu0);
    std::fflush(stdout);
  }
  return 0;
}

const bool registered =
    add("stabilization", "ms per substep with and without the tet stabilisation, per shipped scene and backend",
        &benchStabilization);

}  // namespace
}  // namespace mfem::bench
