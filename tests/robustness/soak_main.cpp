// meshless-soak [--frames N] [--seed S] [--max-substeps N] [--frame-cap N] [--max-kv-over-e R] [--min-kv-over-e R] [--threads T] [--trace] [--status-every N]
//               [--strict] [--backend cpu|gpu] [--cfl-safety C] [--save-restore FILE.json] [SCENE.json]
// --max-substeps is the slider budget (a change needing more is rejected); --frame-cap N caps every
// frame's substeps as the viewer's --max-substeps does (500 there; default here: no cap).
// --save-restore writes the scene with the settings of the first watchdog restore (when there is one),
// so that the case can be replayed in the viewer or with meshless-fem --headless.
// --backend gpu runs the GPU solver in a headless EGL context (when built with it).
// Runs the CPU solver soak (soak.h) on a scene (default: data/scenes/liver.json) and prints one
// line (--status-every N adds a status line every N frames to --trace's events); exit 0 when
// every frame stayed finite (after the watchdog; --strict: and under the runaway speed limit, with
// no watchdog), 1 when not, 2 on bad arguments.
#include "mesh/load_mesh.h"
#include "sim/scene.h"
#include "soak.h"
#include "gl/headless_context.h"
#include "soak_gpu.h"

#include <chrono>
#include <cstdlib>
#include <exception>
#include <filesystem>
#include <iostream>
#include <string>

int main(int argc, char** argv) {
  mfem::test::SoakOptions o;
  std::string scene = std::string(MFEM_DATA_DIR) + "/scenes/liver.json";
  std::string backend = "cpu";
  double cflSafety = 0.0;  // > 0: overrides the scene's settings.cflSafety
  std::string saveRestore;
  try {
    for (int i = 1; i < argc; ++i) {
      const std::string a = argv[i];
      const bool hasValue = i + 1 < argc;
      if (a == "--frames" && hasValue) o.frames = std::stoi(argv[++i]);
      else if (a == "--seed" && hasValue) o.seed = std::stoull(argv[++i]);
      else if (a == "--max-substeps" && hasValue) o.maxSubstepsPerFrame = std::stoi(argv[++i]);
      else if (a == "--frame-cap" && hasValue) o.frameCap = std::stoi(argv[++i]);
      else if (a == "--max-kv-over-e" && hasValue) o.maxKvOverE = std::stod(argv[++i]);
      else if (a == "--min-kv-over-e" && hasValue) o.minKvOverE = std::stod(argv[++i]);
      else if (a == "--trace") o.trace = &std::cerr;
      else if (a == "--status-every" && hasValue) o.statusEvery = std::stoi(argv[++i]);
      else if (a == "--strict") o.watchdog = false;
      else if (a == "--cfl-safety" && hasValue) cflSafety = std::stod(argv[++i]);
      else if (a == "--backend" && hasValue) backend = argv[++i];
      else if (a == "--save-restore" && hasValue) saveRestore = argv[++i];
      else if (a == "--threads" && hasValue) o.threads = static_cast<unsigned>(std::stoul(argv[++i]));
      else if (!a.starts_with("--")) scene = a;
      else throw std::invalid_argument(a);
    }
  } catch (const std::exception& e) {
    std::cerr << "meshless-soak: bad argument (" << e.what() << ")\n";
    return 2;
  }
  try {
    mfem::sim::Scene s = mfem::sim::loadScene(scene);
    if (cflSafety > 0.0) s.settings.cflSafety = cflSafety;
    const auto start = std::chrono::steady_clock::now();
    mfem::test::SoakResult r;
    if (backend == "cpu") {
      r = mfem::test::runSoak(mfem::mesh::loadMesh(s.mesh), s.settings, o);
    } else if (backend == "gpu") {
      const mfem::gl::HeadlessContext context;
      context.bindFramebuffer();  // transform feedback needs a complete FBO without a surface
      r = mfem::test::runSoak(*mfem::test::makeGpuSoakBody(mfem::mesh::loadMesh(s.mesh), s.settings), o);
    } else {
      std::cerr << "meshless-soak: --backend must be cpu or gpu\n";
      return 2;
    }
    const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    if (!saveRestore.empty() && r.watchdogRestores > 0) {
      mfem::sim::Scene restored = s;
      restored.settings = r.firstRestoreSettings;
      restored.mesh = std::filesystem::absolute(s.mesh);
      mfem::sim::saveScene(saveRestore, restored, true);
      std::cout << "the first restore's settings: " << saveRestore << '\n';
    }
    std::cout << scene << " (" << backend << (o.frameCap > 0 ? ", frame cap " + std::to_string(o.frameCap) : std::string())
              << ") seed " << o.seed << ": " << mfem::test::describe(r) << " [" << seconds << " s]\n";
    return r.ok() ? 0 : 1;
  } catch (const std::exception& e) {
    std::cerr << "meshless-soak: " << e.what() << '\n';
    return 1;
  }
}
