// meshless-bench stabilization [--scenes liver,spx-drop,beam,raptor] [--repeats N] [--baseline PROGRAM]:
// what the tet stabilisation costs per substep (docs/DESIGN.md section 3, pass STABILIZE), per
// shipped scene and backend: ms per substep at c = 0 and at the scene's own c, the CPU reference on
// all threads and the GPU solver (wall clock, glFinish after each batch), each the fastest of N
// interleaved batches (default 3) so that a busy machine's noise shrinks, with the neighbour counts
// the cost follows (MLS pairs per point in STRAIN and FORCE against tet pairs per point in
// STABILIZE). --baseline PROGRAM: also the liver as a user times it, `meshless-fem --headless
// --frames 120`, with PROGRAM (another build's meshless-fem) against this build's.
#include "app/paths.h"
#include "bench/frame_cost.h"
#include "bench/registry.h"
#include "bench/report_common.h"
#include "bench/sim_timing.h"
#include "gl/debug.h"
#include "gl/headless_context.h"
#include "mesh/load_mesh.h"
#include "sim/core/precompute.h"
#include "sim/scene.h"

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <limits>
#include <string>
#include <thread>
#include <vector>

namespace mfem::bench {

StabilizationTable stabilizationRows(const std::vector<std::string>& scenes, int repeats) {
  StabilizationTable t;
  const unsigned threads = std::max(1u, std::thread::hardware_concurrency());
  char line[512];
  report::echo(t.markdown, "| scene | points | MLS pairs / point | tet pairs / point | c | CPU ms, c = 0 | CPU ms | CPU ratio | "
                           "GPU ms, c = 0 | GPU ms | GPU ratio |\n|---|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|\n");
  for (const std::string& name : scenes) {
    const sim::Scene scene = sim::loadScene(app::dataDir() / "scenes" / (name + ".json"));
    if (!std::filesystem::exists(scene.mesh)) {
      std::fprintf(stderr, "%s absent: %s skipped\n", scene.mesh.string().c_str(), name.c_str());
      continue;
    }
    const mesh::TetMesh mesh = mesh::loadMesh(scene.mesh);
    sim::Settings plain = scene.settings;
    plain.material.stabilization = 0.0;
    const sim::core::PointData d =
        sim::core::initPointData(mesh, scene.settings.kernel, scene.settings.support, scene.settings.material.density,
                                  scene.settings.integration);
    StabilizationRow r;
    r.scene = name;
    r.points = d.size();
    r.mlsPairsPerPoint = double(d.neighbours.size()) / double(d.size());
    r.tetPairsPerPoint = double(d.tetPairs.size()) / double(d.size());
    r.c = scene.settings.material.stabilization;
    r.cpuPlain = r.cpuStabilized = r.gpuPlain = r.gpuStabilized = std::numeric_limits<double>::infinity();
    for (int k = 0; k < repeats; ++k) {
      r.cpuPlain = std::min(r.cpuPlain, cpuMsPerSubstep(mesh, plain, threads));
      r.cpuStabilized = std::min(r.cpuStabilized, cpuMsPerSubstep(mesh, scene.settings, threads));
      r.gpuPlain = std::min(r.gpuPlain, gpuTiming(mesh, plain).wallMsPerSubstep);
      r.gpuStabilized = std::min(r.gpuStabilized, gpuTiming(mesh, scene.settings).wallMsPerSubstep);
    }
    std::snprintf(line, sizeof line, "| %s | %zu | %.1f | %.1f | %s | %.3f | %.3f | %.2f | %.3f | %.3f | %.2f |\n",
                  name.c_str(), r.points, r.mlsPairsPerPoint, r.tetPairsPerPoint, report::num(r.c).c_str(), r.cpuPlain,
                  r.cpuStabilized, r.cpuStabilized / r.cpuPlain, r.gpuPlain, r.gpuStabilized, r.gpuStabilized / r.gpuPlain);
    report::echo(t.markdown, line);
    t.rows.push_back(r);
  }
  return t;
}

namespace {

// Wall seconds of `program --headless --frames 120 --backend B` (its own default scene, the liver);
// throws when it fails.
double userRun(const std::filesystem::path& program, const std::string& backend) {
  const std::string command = "'" + program.string() + "' --headless --frames 120 --backend " + backend + " > /dev/null 2>&1";
  const auto t0 = std::chrono::steady_clock::now();
  if (std::system(command.c_str()) != 0) throw std::runtime_error("failed: " + command);
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

}  // namespace

std::filesystem::path thisBuildsViewer() {
  return std::filesystem::read_symlink("/proc/self/exe").parent_path() / "meshless-fem";
}

HeadlineTable headlineRows(const std::filesystem::path& baseline, const std::filesystem::path& current, int repeats) {
  HeadlineTable t;
  char line[512];
  report::echo(t.markdown, "| backend | baseline s | this build s | ratio |\n|---|---:|---:|---:|\n");
  for (const std::string backend : {"cpu", "gpu"}) {
    HeadlineRow r{backend, std::numeric_limits<double>::infinity(), std::numeric_limits<double>::infinity()};
    for (int k = 0; k < repeats; ++k) {
      r.baselineSeconds = std::min(r.baselineSeconds, userRun(baseline, backend));
      r.seconds = std::min(r.seconds, userRun(current, backend));
    }
    std::snprintf(line, sizeof line, "| %s | %.2f | %.2f | %.2f |\n", backend.c_str(), r.baselineSeconds, r.seconds,
                  r.seconds / r.baselineSeconds);
    report::echo(t.markdown, line);
    t.rows.push_back(r);
  }
  return t;
}

namespace {

int benchStabilization(const std::vector<std::string>& args) {
  std::vector<std::string> scenes{"liver", "spx-drop", "beam", "raptor"};
  int repeats = 3;
  std::filesystem::path baseline;
  for (std::size_t a = 0; a < args.size(); ++a) {
    const bool valued = a + 1 < args.size();
    if (valued && args[a] == "--scenes") scenes = report::splitCommas(args[++a]);
    else if (valued && args[a] == "--repeats") repeats = std::max(1, std::stoi(args[++a]));
    else if (valued && args[a] == "--baseline") baseline = args[++a];
    else {
      std::fprintf(stderr, "usage: meshless-bench stabilization [--scenes a,b] [--repeats N] [--baseline PROGRAM]\n");
      return 2;
    }
  }
  gl::HeadlessContext context;
  std::printf("GL: %s\nCPU: %u hardware threads; fastest of %d interleaved batches\n\n", gl::describeContext().c_str(),
              std::max(1u, std::thread::hardware_concurrency()), repeats);
  stabilizationRows(scenes, repeats);
  if (!baseline.empty()) {
    std::printf("\n");
    headlineRows(baseline, thisBuildsViewer(), repeats);
  }
  return 0;
}

const bool registered =
    add("stabilization", "ms per substep with and without the tet stabilisation, per shipped scene and backend",
        &benchStabilization);

}  // namespace
}  // namespace mfem::bench
