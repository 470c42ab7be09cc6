#pragma once
// Soak of the CPU reference solver: many frames of random mouse drags and random slider changes,
// run as the viewer's CPU backend runs them. After every frame the numerical watchdog's rule is
// applied (sim::runawaySpeedLimit: a non-finite value, or a speed above ten times the scene's
// physical speeds). By default the watchdog then restores the state, as in the viewer, and the soak
// counts the restores (watchdogRestores) and fails only on a state that is still non-finite; strict
// mode (watchdog = false) fails at the first runaway frame instead. Distance from rest is reported,
// not judged: a soft, dense liver hanging from its fixed top legitimately stretches to several body
// lengths (StVK: E = 100 Pa, 2e4 kg/m^3 hangs to ~10 diagonals), while a blow-up shows as speed
// long before it shows as distance.
//
// Drags: now and then a random point is grabbed where it is (as the viewer's pick does) and the
// mouse wanders 2% of the rest diagonal per frame for 10..120 frames, staying within half a diagonal
// of the point's rest position; the solver's drag spring (settings.dragStiffness) pulls it along.
//
// The sliders move within the viewer's ranges (src/app/panel_simulation.cpp): E 1e2..1e10 Pa
// (log), nu 0..0.49, density 10..2e4 kg/m^3 (log), frame dt 1e-4..0.05 s (log), damping 0..50 1/s,
// kv 0..1e7 Pa, support 1.2..4 edges, kernel, substeps auto or a manual count. Three exceptions,
// all reported by the soak instead of being hidden (and kernel/support changes restart the body
// from rest: sim::needsPrecompute):
//   - a change that would need more than maxSubstepsPerFrame substeps per frame is rejected
//     (counted in rejectedChanges): a budget on the soak's run time, not a cap on a frame. The soak
//     never runs fewer substeps than the CFL rule (sim::substepsPerFrame with the solver's measured
//     stretch) asks for: once accepted, a frame runs whatever automatic substepping needs, even past
//     the budget (when the state stretches; maxSubstepsRun reports it);
//   - kv is drawn in [0, 1e7] and then kept <= maxKvOverE * E (infinity: the slider's full range;
//     kv adds to the P-wave modulus, so a large kv costs substeps: Soak.KvSliderAtMaximumStaysFinite);
//   - a manual substep count is drawn between the CFL count and 400, a change that leaves a manual
//     count below the CFL count is rejected, and a manual count that the CFL count overtakes later
//     (the state stretched) is switched back to automatic (manualBelowCfl): fewer substeps than the
//     CFL rule is an explicit integrator's known blow-up, which the CPU solver does not guard.
#include "mesh/tet_mesh.h"
#include "sim/core/settings.h"
#include "sim/core/step_policy.h"

#include <cmath>
#include <cstdint>
#include <memory>
#include <optional>
#include <ostream>
#include <string>
#include <vector>

namespace mfem::test {

struct SoakOptions {
  int frames = 200;
  std::uint64_t seed = 1;
  int maxSubstepsPerFrame = 64;  // slider changes needing more are rejected (see above)
  unsigned threads = 1;          // CpuSolver threads (0 = all)
  double maxKvOverE = INFINITY;  // see the note on kv above; infinity = the slider's full range
  double minKvOverE = 0.0;       // > 0: kv kept >= minKvOverE * E (an experiment: inversion resistance)
  std::ostream* trace = nullptr;  // when set: one line per accepted change (frame, change, substeps)
  bool keepCfl = true;            // false: leave a manual count below the CFL count (tests the detector)
  // true: the CPU watchdog restores a runaway frame, as in the viewer (counted in watchdogRestores);
  // false (strict): the first runaway frame ends the soak as a failure.
  bool watchdog = true;
  int statusEvery = 0;            // > 0 and trace set: one status line every statusEvery frames
  // > 0: every frame's substep cap, as the viewer's (--max-substeps, 500 by default): past it a frame
  // runs in slow motion (sim::planSubsteps) and the CPU's in-frame re-plan keeps to it. 0: none.
  int frameCap = 0;
};

struct SoakResult {
  int frames = 0;                 // frames run (stops at the first bad one)
  long long substeps = 0;         // total
  int settingsChanges = 0;        // accepted slider changes
  int rejectedChanges = 0;        // over maxSubstepsPerFrame, or a manual count below the CFL count
  int manualBelowCfl = 0;         // manual counts switched back to automatic (see above)
  int maxSubstepsRun = 0;         // most substeps any frame planned (the total above counts the same)
  int maxSubstepsExecuted = 0;    // most substeps any frame ran (the CPU's in-frame re-splits included)
  int precomputes = 0;            // kernel/support changes (re-run the precompute)
  int drags = 0;                  // drags started
  double maxDisplacement = 0.0;   // m, over all frames and points
  double diagonal = 0.0;          // rest bounding-box diagonal, m
  double maxSpeedRatio = 0.0;     // largest max_i |v_i| / sim::runawaySpeedLimit over the frames (before the watchdog)
  double maxStretch = 1.0;        // largest SoakBody::maxStretch() after any frame (GPU: the watchdog's, a frame or two old)
  // The folded-mesh meter (render tets with negative deformed volume) after every frame, where the body has it:
  std::size_t maxInvertedTets = 0;    // worst frame
  std::size_t finalInvertedTets = 0;  // the last frame
  int framesWithInvertedTets = 0;     // frames with at least one
  bool invertedTetsMeasured = false;  // false: the body has no meter (nothing above was measured)
  int watchdogRestores = 0;       // frames the watchdog restored (options.watchdog)
  int firstRestoreFrame = -1;
  std::string firstRestoreCause;  // the watchdog's cause and the slider change before it
  sim::Settings firstRestoreSettings;  // the settings at the first restore (meshless-soak --save-restore)
  int firstBadFrame = -1;         // strict: first runaway frame; else first frame non-finite after the watchdog; -1 = none
  std::string lastChange;         // the slider change before firstBadFrame (or the last one)
  bool ok() const { return firstBadFrame < 0 && frames > 0; }
};

// What the soak drives: one solver and its watchdog, as a viewer backend runs them. The CPU body is
// below (makeCpuSoakBody); the GPU one is in soak_gpu.h (it needs a GL context).
class SoakBody {
 public:
  virtual ~SoakBody() = default;
  virtual const sim::Settings& settings() const = 0;
  virtual void setSettings(const sim::Settings& s) = 0;  // a new precompute restarts from rest
  virtual int substepsPerFrame() const = 0;              // what the next frame runs
  virtual double maxStretch() const = 0;                 // measured (CPU) or assumed 1 (GPU)
  virtual double stiffening() const = 0;                 // the substep rule's (the solver's stiffening())
  virtual sim::StabilityScale stabilityScale() const = 0;  // what the substep rule needs (settings.h)
  virtual double restDiagonal() const = 0;               // m (sim::runawaySpeedLimit's D)
  virtual const std::vector<glm::dvec3>& restPosition() const = 0;
  virtual void setDrag(std::uint32_t point, const glm::dvec3& target, bool active) = 0;
  // One frame under a substep cap (<= 0: none), the watchdog's check included where the backend has
  // it inside; returns the substeps it ran (the CPU's in-frame re-splits included).
  virtual int step(int frameCap) = 0;
  // The frame's state before the watchdog acts (GPU: a readback, which a test may make).
  virtual void readState(std::vector<glm::dvec3>& position, std::vector<glm::dvec3>& velocity) = 0;
  // Lets the watchdog act on the frame just run: the cause when it restored, "" when clean.
  virtual std::string watchdog() = 0;
  virtual std::string energies() { return {}; }  // for --trace: "kinetic K J, elastic U J" (CPU)
  // The folded-mesh meter of the frame just run (render tets with negative deformed volume), or none.
  virtual std::optional<std::size_t> invertedTets() const { return std::nullopt; }
};

std::unique_ptr<SoakBody> makeCpuSoakBody(const mesh::TetMesh& mesh, const sim::Settings& settings, unsigned threads);

// Runs the soak on body starting from its settings (drag forced on), with the frame dt halved
// until a frame needs at most half of maxSubstepsPerFrame substeps (or dt reaches the slider's
// 1e-4 s). Throws std::invalid_argument when the settings fail validateSettings.
SoakResult runSoak(SoakBody& body, const SoakOptions& options);
// The CPU soak: runSoak(*makeCpuSoakBody(mesh, base, options.threads), options).
SoakResult runSoak(const mesh::TetMesh& mesh, const sim::Settings& base, const SoakOptions& options);

// A blow-up for the detector tests: base with E = 1e9 Pa, no damping and 1 manual substep where
// the CFL rule needs hundreds, and options that keep it so (every slider change rejected, the manual
// count not repaired).
struct Runaway {
  sim::Settings settings;
  SoakOptions options;
};
Runaway runawayCase(const sim::Settings& base, int frames);

// One line: frames, substeps, changes, drags, max displacement, max stretch, folded tets, verdict.
std::string describe(const SoakResult& r);

}  // namespace mfem::test
