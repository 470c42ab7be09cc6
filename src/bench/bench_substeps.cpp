// meshless-bench substeps [--scenes liver,spx-drop,beam,raptor] [--frames N] [--backends cpu,gpu]
// [--size PIXELS]: how close the automatic substep rule runs to the state's real stability limit
// (docs/DESIGN.md section 2, Substeps and stability), per shipped scene and backend:
//   automatic: the shipped scene for N frames (its own motion: sag, fall, bend), then N / 2 frames of
//              a scripted drag (the free point farthest from the clamp pulled 15 % of the body's
//              diagonal up): the largest and mean count of substeps a frame ran in each phase (CPU:
//              its in-frame re-splits included; GPU: the plan's count, which its clock never exceeds),
//              ms per substep and ms per frame (glFinish per frame on the GPU);
//   limit:     the smallest fixed count that stays stable undamped (damping 0) through the same
//              script (N frames of motion, N / 2 of the drag): no watchdog event and a finite state,
//              found by bisection between 1 and the largest automatic count (above it, doubling
//              first, when that count is not stable fixed: the automatic run then leans on its guard);
//   HAPT:      the volume draw of the rest mesh at PIXELS^2 (default 1024), ms, for the frame's total;
//   state:     CPU only, every 5th frame of the automatic run: the state's own omega_max^2 (Lanczos
//              about the current positions, core::estimateSpectrum) over the rest one, and the count
//              a plan at it would run (sim::substepsPerFrameAt with that ratio as R), at most; their
//              time is left out of the ms columns.
// The ratio automatic / limit is what the rule wastes (1 would be no margin at all); the state
// column shows how much of it the bound's slack R takes, against the state's own spectrum.
#include "app/paths.h"
#include "bench/frame_cost.h"
#include "bench/either_solver.h"
#include "bench/registry.h"
#include "bench/render_timing.h"
#include "bench/report_common.h"
#include "gl/headless_context.h"
#include "mesh/load_mesh.h"
#include "mesh/mesh_stats.h"
#include "render/offscreen.h"
#include "sim/core/rest_spectrum.h"
#include "sim/cpu/cpu_solver.h"
#include "sim/gpu/gpu_solver.h"
#include "sim/scene.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <memory>

namespace mfem::bench {
namespace {

using Clock = std::chrono::steady_clock;

struct Phase {
  int most = 0;
  double mean = 0.0;
};

// The free point farthest from the fixed points' centroid (none fixed: the highest point), of the
// body's own precompute.
std::uint32_t dragPoint(const sim::core::PointData& d, const sim::Settings& s) {
  const std::vector<std::uint8_t> fixed = sim::core::fixedPoints(d, s);
  const std::vector<glm::dvec3>& x = d.restPosition;
  glm::dvec3 c(0.0);
  std::size_t n = 0;
  for (std::size_t i = 0; i < fixed.size(); ++i)
    if (fixed[i]) c += x[i], ++n;
  std::uint32_t best = 0;
  double far = -1.0;
  for (std::uint32_t i = 0; i < x.size(); ++i) {
    if (fixed[i]) continue;
    const double score = n ? glm::length(x[i] - c / double(n)) : x[i].y;
    if (score > far) far = score, best = i;
  }
  return best;
}

// The script both runs follow: the scene's own motion for `frames` frames, then frames / 2 of the
// drag (the free point farthest from the clamp pulled up by 15 % of the body's diagonal). `frame`
// is called before each frame with whether it is a drag frame.
template <class Frame>
void runScript(EitherSolver& body, const mesh::TetMesh& m, const sim::Settings& s, int frames, Frame frame) {
  const mesh::Box box = mesh::boundingBox(m.position);
  for (int f = 0; f < frames; ++f) frame(false);
  const std::uint32_t p = dragPoint(body.pointData(), s);
  const glm::dvec3 target = m.position[p] + glm::dvec3(0.0, 0.15 * glm::length(box.max - box.min), 0.0);
  for (int f = 0; f < frames / 2; ++f) {
    body.setDrag(p, target, true);
    frame(true);
  }
}

// Whether `substeps` fixed substeps a frame stay stable through the same script undamped: the
// scene's motion, then the drag (a scene at rest, such as the raptor without gravity, only moves
// in the drag; a fixed count is then tested on motion, not on a body that never leaves rest).
bool stableAt(bool onGpu, const mesh::TetMesh& m, sim::Settings s, int substeps, int frames) {
  s.material.damping = 0.0;
  s.drag = true;
  s.substeps = substeps;
  EitherSolver b(onGpu, m, s, true);
  runScript(b, m, s, frames, [&](bool) { b.step(); });
  return b.stable();
}

}  // namespace

double SubstepRow::ratio() const { return limit > 0 ? double(std::max(motionMost, dragMost)) / limit : NAN; }

SubstepTable substepRows(const std::vector<std::string>& scenes,
                         const std::vector<std::string>& backends, int frames, int size) {
  SubstepTable t;
  char line[512];
  std::snprintf(line, sizeof line,
                "| scene | backend | automatic, motion (max / mean) | automatic, drag (max / mean) | smallest stable fixed | "
                "automatic / limit | state omega^2 / rest (max) | at the state's omega^2 (max / limit) | ms per substep | "
                "sim ms per frame | HAPT ms at %d^2 | frame ms |\n"
                "|---|---|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|\n", size);
  report::echo(t.markdown, line);
  for (const std::string& name : scenes) {
    const sim::Scene scene = sim::loadScene(app::dataDir() / "scenes" / (name + ".json"));
    if (!std::filesystem::exists(scene.mesh)) {
      std::fprintf(stderr, "%s absent: %s skipped\n", scene.mesh.string().c_str(), name.c_str());
      continue;
    }
    const mesh::TetMesh m = mesh::loadMesh(scene.mesh);
    double hapt = NAN;
    if (size > 0) {  // --size 0: no HAPT timing
      render::OffscreenTarget target(size, size, GL_RGBA16F);
      target.bind();
      hapt = timeRestMesh(m, size, 3).volume.wall;
    }
    for (const std::string& backend : backends) {
      const bool onGpu = backend == "gpu";
      sim::Settings s = scene.settings;
      s.substeps = 0;
      s.drag = true;
      EitherSolver body(onGpu, m, s, true);
      Phase motion, drag;
      long substeps = 0;
      int frame = 0, stateMost = 0;
      double stateRise = NAN, sampling = 0.0;  // sampling: seconds spent on the state's spectrum
      // The solver's own cached rest estimate (the same Lanczos, so a state at rest gives exactly 1).
      const sim::StabilityScale scale = onGpu ? sim::StabilityScale{} : body.cpu()->stabilityScale();
      const Clock::time_point t0 = Clock::now();
      runScript(body, m, s, frames, [&](bool dragging) {
        Phase& phase = dragging ? drag : motion;
        const int ran = body.step();
        phase.most = std::max(phase.most, ran);
        phase.mean += ran / double(dragging ? frames / 2 : frames);
        substeps += ran;
        if (!onGpu && ++frame % 5 == 0) {
          const Clock::time_point ts = Clock::now();
          const double rise = sim::core::estimateSpectrum(body.pointData(), s.material, body.cpu()->position()).omegaSquared /
                              scale.restOmegaSquared;
          if (std::isfinite(rise)) {  // a blown-up state has no spectrum (and the rule would throw)
            stateRise = std::isnan(stateRise) ? rise : std::max(stateRise, rise);
            stateMost = std::max(stateMost, sim::substepsPerFrameAt(s, scale, rise));
          }
          sampling += std::chrono::duration<double>(Clock::now() - ts).count();
        }
      });
      const double ms = 1e3 * (std::chrono::duration<double>(Clock::now() - t0).count() - sampling);
      const int most = std::max(motion.most, drag.most);
      int lo = 0, hi = most;  // lo unstable (0: none tried), hi stable
      bool autoStable = stableAt(onGpu, m, scene.settings, hi, frames);
      while (!autoStable && hi < 64 * most) {  // the limit lies above the automatic count
        lo = hi;
        hi *= 2;
        autoStable = stableAt(onGpu, m, scene.settings, hi, frames);
      }
      while (autoStable && hi - lo > 1) {
        const int mid = (lo + hi) / 2;
        (stableAt(onGpu, m, scene.settings, mid, frames) ? hi : lo) = mid;
      }
      SubstepRow r{name, backend, motion.most, drag.most, motion.mean, drag.mean, autoStable ? hi : 0,
                   ms / double(substeps), ms / (frames + frames / 2), hapt, stateRise, stateMost};
      const std::string limit = autoStable ? std::to_string(hi) : "> " + std::to_string(hi);
      const std::string state = onGpu ? "-" : report::fixed(stateRise, 3);
      const std::string atState = onGpu ? "-"
                                  : std::to_string(stateMost) +
                                        (autoStable ? " / " + report::fixed(double(stateMost) / hi, 2) : std::string());
      std::snprintf(line, sizeof line, "| %s | %s | %d / %.1f | %d / %.1f | %s | %s | %s | %s | %.3f | %.1f | %.1f | %.1f |\n",
                    name.c_str(), backend.c_str(), r.motionMost, r.motionMean, r.dragMost, r.dragMean, limit.c_str(),
                    autoStable ? report::fixed(r.ratio(), 2).c_str() : "-", state.c_str(), atState.c_str(),
                    r.msPerSubstep, r.simMsPerFrame, hapt, r.simMsPerFrame + hapt);
      report::echo(t.markdown, line);
      t.rows.push_back(r);
    }
  }
  return t;
}

namespace {

int benchSubsteps(const std::vector<std::string>& args) {
  std::vector<std::string> scenes{"liver", "spx-drop", "beam", "raptor"}, backends{"cpu", "gpu"};
  int frames = 120, size = 1024;
  for (std::size_t a = 0; a < args.size(); a += 2) {
    const bool valued = a + 1 < args.size();
    if (valued && args[a] == "--scenes") scenes = report::splitCommas(args[a + 1]);
    else if (valued && args[a] == "--backends") backends = report::splitCommas(args[a + 1]);
    else if (valued && args[a] == "--frames") frames = std::stoi(args[a + 1]);
    else if (valued && args[a] == "--size") size = std::stoi(args[a + 1]);
    else {
      std::fprintf(stderr, "usage: meshless-bench substeps [--scenes a,b] [--backends cpu,gpu] [--frames N] [--size PIXELS]\n");
      return 2;
    }
  }
  gl::HeadlessContext context(64, 64);
  substepRows(scenes, backends, frames, size);
  return 0;
}

const bool registered = add("substeps", "automatic substeps against the smallest stable fixed count, per shipped scene",
                            &benchSubsteps);

}  // namespace
}  // namespace mfem::bench
