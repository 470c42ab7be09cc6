#include "soak.h"

#include "sim/cpu/cpu_solver.h"
#include "sim/cpu/state_watchdog.h"

#include <algorithm>
#include <cmath>
#include <random>
#include <sstream>

namespace mfem::test {
namespace {

using sim::cpu::CpuSolver;

struct Rng {
  std::mt19937_64 engine;
  double uniform(double lo, double hi) { return std::uniform_real_distribution<double>(lo, hi)(engine); }
  double logUniform(double lo, double hi) { return std::exp(uniform(std::log(lo), std::log(hi))); }
  int integer(int lo, int hi) { return std::uniform_int_distribution<int>(lo, hi)(engine); }
  bool chance(double p) { return uniform(0.0, 1.0) < p; }
};

// Changes one slider of s at random, within the viewer's range; returns what it did.
std::string moveOneSlider(sim::Settings& s, Rng& rng, int stableSubsteps) {
  std::ostringstream what;
  switch (rng.integer(0, 8)) {
    case 0: what << "E=" << (s.material.E = rng.logUniform(1e2, 1e10)); break;
    case 1: what << "nu=" << (s.material.nu = rng.uniform(0.0, 0.49)); break;
    case 2: what << "density=" << (s.material.density = rng.logUniform(10.0, 2e4)); break;
    case 3: what << "dt=" << (s.dt = rng.logUniform(1e-4, 0.05)); break;
    case 4: what << "damping=" << (s.material.damping = rng.uniform(0.0, 50.0)); break;
    case 5: what << "kv=" << (s.material.kv = rng.chance(0.5) ? 0.0 : rng.uniform(0.0, 1e7)); break;
    case 6: what << "kernel=" << int(s.kernel = sim::Kernel(rng.integer(0, 2))); break;
    case 7: what << "support=" << (s.support = rng.uniform(1.2, 4.0)); break;
    default:
      s.substeps = rng.chance(0.5) ? 0 : rng.integer(std::min(stableSubsteps, 400), 400);
      what << "substeps=" << s.substeps;
  }
  return what.str();
}

// Largest |x - X| over the points, or +inf when any position or velocity is not finite.
double maxDisplacement(const std::vector<glm::dvec3>& x, const std::vector<glm::dvec3>& v, const std::vector<glm::dvec3>& X) {
  double worst = 0.0;
  for (std::size_t i = 0; i < X.size(); ++i) {
    if (!std::isfinite(x[i].x + x[i].y + x[i].z + v[i].x + v[i].y + v[i].z)) return INFINITY;
    worst = std::max(worst, glm::length(x[i] - X[i]));
  }
  return worst;
}

double maxSpeed(const std::vector<glm::dvec3>& v) {
  double worst = 0.0;
  for (const auto& u : v) worst = std::max(worst, glm::length(u));
  return worst;
}

// What the automatic substep rule asks for with the body's current settings and state, whatever the mode.
int cflSubsteps(const SoakBody& body) {
  sim::Settings automatic = body.settings();
  automatic.substeps = 0;
  return sim::substepsPerFrameAt(automatic, body.stabilityScale(), body.stiffening());
}

// Tries a random slider change; keeps it unless it needs more than the substep budget. A manual
// count is drawn at or above the CFL count, and a change that leaves a manual count below the CFL
// count (e.g. E raised in manual mode) is rejected too.
// Returns whether the change (accepted or tried) restarted the body from rest (sim::needsRestart).
bool maybeChangeSettings(SoakBody& body, Rng& rng, const SoakOptions& o, SoakResult& r, int frame) {
  sim::Settings next = body.settings();
  const std::string what = moveOneSlider(next, rng, cflSubsteps(body));
  next.material.kv = std::max(std::min(next.material.kv, o.maxKvOverE * next.material.E), o.minKvOverE * next.material.E);
  const sim::Settings before = body.settings();
  const bool rebuilds = sim::needsPrecompute(before, next), restarts = sim::needsRestart(before, next);
  const std::string energyBefore = o.trace ? body.energies() : std::string();
  body.setSettings(next);
  if (body.substepsPerFrame() > o.maxSubstepsPerFrame || body.substepsPerFrame() < cflSubsteps(body)) {
    body.setSettings(before);
    ++r.rejectedChanges;
    return restarts;  // the trial restarted the body all the same
  }
  r.precomputes += rebuilds ? 1 : 0;
  ++r.settingsChanges;
  r.lastChange = what;
  if (o.trace)
    *o.trace << "frame " << frame << ": " << what << " -> " << body.substepsPerFrame() << " substeps (the automatic rule needs "
             << cflSubsteps(body) << ", max stretch " << body.maxStretch() << "; before: " << energyBefore
             << ", after: " << body.energies() << ")\n";
  return restarts;
}

// A manual count the CFL count has overtaken since (the state stretched) goes back to automatic.
void keepSubstepsValid(SoakBody& body, const SoakOptions& o, SoakResult& r) {
  if (!o.keepCfl || body.settings().substeps == 0 || body.substepsPerFrame() >= cflSubsteps(body)) return;
  sim::Settings automatic = body.settings();
  automatic.substeps = 0;
  body.setSettings(automatic);
  ++r.manualBelowCfl;
}

class CpuSoakBody final : public SoakBody {
 public:
  CpuSoakBody(const mesh::TetMesh& mesh, const sim::Settings& settings, unsigned threads) : solver_(mesh, settings, threads) {}
  const sim::Settings& settings() const override { return solver_.settings(); }
  void setSettings(const sim::Settings& s) override { solver_.setSettings(s); }
  int substepsPerFrame() const override { return solver_.substepsPerFrame(); }
  double maxStretch() const override { return solver_.maxStretch(); }
  double stiffening() const override { return solver_.stiffening(); }
  sim::StabilityScale stabilityScale() const override { return solver_.stabilityScale(); }
  double restDiagonal() const override { return solver_.pointData().restDiagonal; }
  const std::vector<glm::dvec3>& restPosition() const override { return solver_.pointData().restPosition; }
  void setDrag(std::uint32_t point, const glm::dvec3& target, bool active) override { solver_.setDrag(point, target, active); }
  int step(int frameCap) override {
    solver_.step(solver_.substepPlan(frameCap));
    return solver_.substepsRun();
  }
  void readState(std::vector<glm::dvec3>& x, std::vector<glm::dvec3>& v) override {
    x = solver_.position();
    v = solver_.velocity();
  }
  std::string watchdog() override { return watchdog_.check(solver_) ? watchdog_.lastCause() : std::string(); }
  std::optional<std::size_t> invertedTets() const override { return solver_.invertedTets(); }
  std::string energies() override {
    std::ostringstream e;
    e << "kinetic " << solver_.kineticEnergy() << " J, elastic " << solver_.elasticEnergy() << " J";
    return e.str();
  }

 private:
  CpuSolver solver_;
  sim::cpu::StateWatchdog watchdog_;  // as the viewer's CPU backend runs it (app::CpuSimulation)
};

}  // namespace

std::unique_ptr<SoakBody> makeCpuSoakBody(const mesh::TetMesh& mesh, const sim::Settings& settings, unsigned threads) {
  return std::make_unique<CpuSoakBody>(mesh, settings, threads);
}

SoakResult runSoak(const mesh::TetMesh& mesh, const sim::Settings& base, const SoakOptions& o) {
  sim::Settings start = base;
  start.drag = true;
  return runSoak(*makeCpuSoakBody(mesh, start, o.threads), o);
}

SoakResult runSoak(SoakBody& body, const SoakOptions& o) {
  sim::Settings start = body.settings();
  start.drag = true;
  body.setSettings(start);
  // Start within half the budget by shortening the frame dt (a slider too), never below its 1e-4 s.
  while (body.substepsPerFrame() > std::max(1, o.maxSubstepsPerFrame / 2) && start.dt > 2e-4) {
    start.dt *= 0.5;
    body.setSettings(start);
  }
  Rng rng{std::mt19937_64(o.seed)};
  SoakResult r;
  const std::vector<glm::dvec3>& rest = body.restPosition();
  r.diagonal = body.restDiagonal();
  const auto points = static_cast<int>(rest.size());
  std::vector<glm::dvec3> x, v;
  int dragFrames = 0;
  std::uint32_t dragPoint = 0;
  glm::dvec3 target(0.0);
  for (int frame = 0; frame < o.frames; ++frame) {
    // A restart from rest releases the grab (both solvers' reset(); in the viewer the held mouse then
    // grabs the point under it afresh). Renewing the old drag instead would pull the rested point
    // toward a target up to half a diagonal away in one frame: with k_drag = 20,000 s^-2 on a
    // 722 Pa liver that tears it apart.
    if (rng.chance(1.0 / 20.0) && maybeChangeSettings(body, rng, o, r, frame)) dragFrames = 0;
    if (dragFrames == 0 && rng.chance(1.0 / 30.0)) {
      dragPoint = static_cast<std::uint32_t>(rng.integer(0, points - 1));
      target = x.empty() ? rest[dragPoint] : x[dragPoint];  // the grab starts where the point is, as in the viewer
      dragFrames = rng.integer(10, 120);
      ++r.drags;
    }
    if (dragFrames > 0) {  // the mouse wanders, staying within half a diagonal of the grabbed point's rest
      target += 0.02 * r.diagonal * glm::dvec3(rng.uniform(-1, 1), rng.uniform(-1, 1), rng.uniform(-1, 1));
      const glm::dvec3 offset = target - rest[dragPoint];
      if (glm::length(offset) > 0.5 * r.diagonal) target = rest[dragPoint] + offset * (0.5 * r.diagonal / glm::length(offset));
      body.setDrag(dragPoint, target, --dragFrames > 0);
    }
    keepSubstepsValid(body, o, r);
    const int planned = sim::planSubsteps(body.settings(), body.substepsPerFrame(), o.frameCap).count;
    r.substeps += planned;
    r.maxSubstepsRun = std::max(r.maxSubstepsRun, planned);
    r.maxSubstepsExecuted = std::max(r.maxSubstepsExecuted, body.step(o.frameCap));
    r.frames = frame + 1;
    body.readState(x, v);
    const double d = maxDisplacement(x, v, rest);
    const double speed = maxSpeed(v), limit = sim::runawaySpeedLimit(body.settings(), r.diagonal);
    r.maxDisplacement = std::max(r.maxDisplacement, d);
    r.maxSpeedRatio = std::max(r.maxSpeedRatio, speed / limit);
    if (std::isfinite(body.maxStretch())) r.maxStretch = std::max(r.maxStretch, body.maxStretch());
    if (const std::optional<std::size_t> folded = body.invertedTets()) {
      r.invertedTetsMeasured = true;
      r.finalInvertedTets = *folded;
      r.maxInvertedTets = std::max(r.maxInvertedTets, *folded);
      r.framesWithInvertedTets += *folded > 0 ? 1 : 0;
    }
    if (o.trace && o.statusEvery > 0 && frame % o.statusEvery == 0)
      *o.trace << "status " << frame << ": max displacement " << d << " m, max stretch " << body.maxStretch() << ", "
               << body.substepsPerFrame() << " substeps, max speed " << speed << " m/s (limit " << limit << "), "
               << body.energies() << "\n";
    const bool runaway = !(d < INFINITY && speed <= limit);  // the watchdog's rule
    if (runaway && !o.watchdog) {
      r.firstBadFrame = frame;
      break;
    }
    if (!o.watchdog) continue;
    if (const std::string cause = body.watchdog(); !cause.empty()) {
      if (r.watchdogRestores++ == 0) {
        r.firstRestoreFrame = frame;
        r.firstRestoreCause = cause + " after " + r.lastChange;
        r.firstRestoreSettings = body.settings();
      }
      if (o.trace) *o.trace << "frame " << frame << ": watchdog restored the state (" << cause << ")\n";
      body.readState(x, v);
      if (maxDisplacement(x, v, rest) == INFINITY) {
        r.firstBadFrame = frame;
        break;
      }
    }
  }
  return r;
}

Runaway runawayCase(const sim::Settings& base, int frames) {
  Runaway r{base, {}};
  r.settings.material.E = 1e9;
  r.settings.material.damping = 0.0;
  r.settings.substeps = 1;
  r.options.frames = frames;
  r.options.maxSubstepsPerFrame = 1;  // rejects every slider change, so the unstable settings stay
  r.options.keepCfl = false;          // and the harness must not repair the manual count
  return r;
}

std::string describe(const SoakResult& r) {
  std::ostringstream s;
  s << r.frames << " frames, " << r.substeps << " substeps, " << r.settingsChanges << " slider changes ("
    << r.precomputes << " precomputes, " << r.rejectedChanges << " rejected over the substep budget or below the CFL count, "
    << r.manualBelowCfl << " manual counts overtaken by the CFL count), at most " << r.maxSubstepsRun
    << " substeps planned in a frame (" << r.maxSubstepsExecuted << " run), " << r.drags
    << " drags, max displacement " << r.maxDisplacement << " m (diagonal " << r.diagonal << " m), max speed "
    << r.maxSpeedRatio << " x the runaway limit, max stretch " << r.maxStretch << ", folded render tets "
    << (r.invertedTetsMeasured ? std::to_string(r.maxInvertedTets) + " in the worst frame, " + std::to_string(r.finalInvertedTets) +
                                     " at the end, " + std::to_string(r.framesWithInvertedTets) + " frames with any"
                               : std::string("not measured"))
    << ", " << r.watchdogRestores << " watchdog restores"
    << (r.watchdogRestores > 0 ? " (first at frame " + std::to_string(r.firstRestoreFrame) + ": " + r.firstRestoreCause + ")" : "")
    << ": "
    << (r.ok() ? "finite" : "FAILED at frame " + std::to_string(r.firstBadFrame) + " after " + r.lastChange);
  return s.str();
}

}  // namespace mfem::test
