// meshless-bench sim [--quick] [--cpu-max N] [--sizes a,b,...] [--model M] [--scene FILE]: ms per substep
// and points per second of the CPU reference (1 thread, all threads) and the GPU transform-feedback
// path on lattice beams (n x n x 4n points, 1 cm spacing, clamped at z = 0, E = 1 MPa, nu = 0.3), plus
// GPU bytes per point. --model KEY sets material.model (a key of sim::materialModels()); --scene times that
// scene's mesh under its own settings (one row) instead of the lattices.
// GPU time is GL_TIME_ELAPSED around a batch of substeps (this benchmark may wait for results).
#include "bench/registry.h"
#include "bench/sim_timing.h"
#include "gl/debug.h"
#include "gl/handles.h"
#include "gl/headless_context.h"
#include "mesh/generate_beam.h"
#include "mesh/load_mesh.h"
#include "sim/scene.h"
#include "sim/cpu/cpu_solver.h"
#include "sim/gpu/gpu_solver.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <string>
#include <thread>
#include <utility>
#include <vector>

namespace mfem::bench {
namespace {

std::vector<int> parseSizes(const std::string& list) {
  std::vector<int> sizes;
  std::size_t start = 0;
  while (start < list.size()) {
    const std::size_t comma = list.find(',', start);
    sizes.push_back(std::stoi(list.substr(start, comma - start)));
    start = comma == std::string::npos ? list.size() : comma + 1;
  }
  return sizes;
}

std::string rate(double ms, std::size_t points) {
  char s[32];
  std::snprintf(s, sizeof(s), "%.3g", double(points) / (1e-3 * ms));
  return s;
}

int benchSim(const std::vector<std::string>& args) {
  // Lattice edge n: n x n x 4n points = 256, 864, 10976, 97556, 1000188.
  std::vector<int> edges = {4, 6, 14, 29, 63};
  std::size_t cpuMax = 200000;  // CPU columns skipped above this many points (minutes at 1M here)
  std::string model, scene;
  for (std::size_t a = 0; a < args.size(); ++a) {
    if (args[a] == "--quick") edges = {4, 6, 14};
    else if (args[a] == "--cpu-max" && a + 1 < args.size()) cpuMax = std::stoul(args[++a]);
    else if (args[a] == "--sizes" && a + 1 < args.size()) edges = parseSizes(args[++a]);
    else if (args[a] == "--model" && a + 1 < args.size()) model = args[++a];
    else if (args[a] == "--scene" && a + 1 < args.size()) scene = args[++a];
    else {
      std::fprintf(stderr, "usage: meshless-bench sim [--quick] [--cpu-max POINTS] [--sizes n1,n2,...] "
                           "[--model KEY] [--scene FILE]\n");
      return 2;
    }
  }
  std::vector<std::pair<mesh::TetMesh, sim::Settings>> cases;
  if (!scene.empty()) {
    const sim::Scene loaded = sim::loadScene(scene);
    cases.emplace_back(mesh::loadMesh(loaded.mesh), loaded.settings);
  } else {
    for (int n : edges) cases.emplace_back(latticeBeam(n), benchSettings());
  }
  for (auto& c : cases)
    if (!model.empty()) sim::applyOverride(c.second, "material.model=" + model);  // its checks and message
  gl::HeadlessContext context;
  const unsigned threads = std::max(1u, std::thread::hardware_concurrency());
  std::printf("GL: %s\nCPU: %u hardware threads\n\n", gl::describeContext().c_str(), threads);
  std::printf("| points | pairs | CPU 1 thread ms | CPU %u threads ms | GPU ms (wall) | GPU ms (GL timer) | "
              "GPU points/s (wall) | CPU %u thr points/s | GPU bytes/point | precompute s |\n"
              "|---|---|---|---|---|---|---|---|---|---|\n", threads, threads);
  for (const auto& [mesh, settings] : cases) {
    const std::size_t points = mesh.position.size();
    const GpuResult gpu = gpuTiming(mesh, settings);
    std::string cpu1 = "skipped", cpuN = "skipped", cpuRate = "-";
    if (points <= cpuMax) {
      const double ms1 = cpuMsPerSubstep(mesh, settings, 1), msN = cpuMsPerSubstep(mesh, settings, threads);
      cpu1 = std::to_string(ms1).substr(0, 7);
      cpuN = std::to_string(msN).substr(0, 7);
      cpuRate = rate(msN, points);
    }
    std::printf("| %zu | %zu | %s | %s | %.4g | %.4g | %s | %s | %.0f | %.2f |\n", points, gpu.pairs,
                cpu1.c_str(), cpuN.c_str(), gpu.wallMsPerSubstep, gpu.msPerSubstep,
                rate(gpu.wallMsPerSubstep, points).c_str(),
                cpuRate.c_str(), gpu.bytesPerPoint, gpu.precomputeSeconds);
    std::fflush(stdout);
  }
  return 0;
}

const bool registered = add("sim", "ms per substep, CPU reference vs GPU passes, lattice beams", &benchSim);

}  // namespace
}  // namespace mfem::bench
