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
double maxDisplacement(const CpuSolver& solver) {
  const auto& X = solver.pointData().restPosition;
  double worst = 0.0;
  for (std::size_t i = 0; i < X.size(); ++i) {
    const auto& x = solver.position()[i];
    const auto& v = solver.velocity()[i];
    if (!std::isfinite(x.x + x.y + x.z + v.x + v.y + v.z)) return INFINITY;
    worst = std::max(worst, glm::length(x - X[i]));
  }
  return worst;
}

double maxSpeed(const CpuSolver& solver) {
  double worst = 0.0;
  for (const auto& v : solver.velocity()) worst = std::max(worst, glm::length(v));
  return worst;
}

double diagonalOf(const mesh::TetMesh& mesh) {
  glm::dvec3 lo(INFINITY), hi(-INFINITY);
  for (const auto& p : mesh.position) {
    lo = glm::min(lo, p);
    hi = glm::max(hi, p);
  }
  return glm::length(hi - lo);
}

// What the CFL rule asks for with the solver's current settings and state, whatever the mode.
int cflSubsteps(const CpuSolver& solver) {
  sim::Settings automatic = solver.settings();
  automatic.substeps = 0;
  return sim::substepsPerFrame(automatic, solver.pointData().minSpacing, solver.maxStretch());
}

// Tries a random slider change; keeps it unless it needs more than the substep budget. A manual
// count is drawn at or above the CFL count, and a change that leaves a manual count below the CFL
// count (e.g. E raised in manual mode) is rejected too.
// Returns true when the change redid the precompute (the solver restarted from rest).
bool maybeChangeSettings(CpuSolver& solver, Rng& rng, const SoakOptions& o, SoakResult& r, int frame) {
  sim::Settings next = solver.settings();
  const std::string what = moveOneSlider(next, rng, cflSubsteps(solver));
  next.material.kv = std::min(next.material.kv, o.maxKvOverE * next.material.E);
  const sim::Settings before = solver.settings();
  const double energyBefore = o.trace ? solver.elasticEnergy() : 0.0;
  const bool rebuilds = sim::needsPrecompute(before, next);
  solver.setSettings(next);
  if (solver.substepsPerFrame() > o.maxSubstepsPerFrame || solver.substepsPerFrame() < cflSubsteps(solver)) {
    solver.setSettings(before);
    ++r.rejectedChanges;
    return false;
  }
  r.precomputes += rebuilds ? 1 : 0;
  ++r.settingsChanges;
  r.lastChange = what;
  if (o.trace)
    *o.trace << "frame " << frame << ": " << what << " -> " << solver.substepsPerFrame() << " substeps (CFL needs "
             << cflSubsteps(solver) << ", max stretch " << solver.maxStretch() << ", elastic " << energyBefore << " -> "
             << solver.elasticEnergy() << " J)\n";
  return rebuilds;
}

// A manual count the CFL count has overtaken since (the state stretched) goes back to automatic.
void keepSubstepsValid(CpuSolver& solver, const SoakOptions& o, SoakResult& r) {
  if (!o.keepCfl || solver.settings().substeps == 0 || solver.substepsPerFrame() >= cflSubsteps(solver)) return;
  sim::Settings automatic = solver.settings();
  automatic.substeps = 0;
  solver.setSettings(automatic);
  ++r.manualBelowCfl;
}

}  // namespace

SoakResult runSoak(const mesh::TetMesh& mesh, const sim::Settings& base, const SoakOptions& o) {
  sim::Settings start = base;
  start.drag = true;
  CpuSolver solver(mesh, start, o.threads);
  // Start within half the budget by shortening the frame dt (a slider too), never below its 1e-4 s.
  while (solver.substepsPerFrame() > std::max(1, o.maxSubstepsPerFrame / 2) && start.dt > 2e-4) {
    start.dt *= 0.5;
    solver.setSettings(start);
  }
  Rng rng{std::mt19937_64(o.seed)};
  sim::cpu::StateWatchdog watchdog;  // as the viewer's CPU backend runs it (app::CpuSimulation)
  SoakResult r;
  r.diagonal = diagonalOf(mesh);
  const auto points = static_cast<int>(solver.position().size());
  int dragFrames = 0;
  std::uint32_t dragPoint = 0;
  glm::dvec3 target(0.0);
  for (int frame = 0; frame < o.frames; ++frame) {
    if (rng.chance(1.0 / 20.0) && maybeChangeSettings(solver, rng, o, r, frame)) watchdog.forget();  // restarted from rest
    if (dragFrames == 0 && rng.chance(1.0 / 30.0)) {
      dragPoint = static_cast<std::uint32_t>(rng.integer(0, points - 1));
      target = solver.pointData().restPosition[dragPoint];
      dragFrames = rng.integer(10, 120);
      ++r.drags;
    }
    if (dragFrames > 0) {  // the mouse wanders, staying within half a diagonal of the grabbed point's rest
      const glm::dvec3 rest = solver.pointData().restPosition[dragPoint];
      target += 0.02 * r.diagonal * glm::dvec3(rng.uniform(-1, 1), rng.uniform(-1, 1), rng.uniform(-1, 1));
      const glm::dvec3 offset = target - rest;
      if (glm::length(offset) > 0.5 * r.diagonal) target = rest + offset * (0.5 * r.diagonal / glm::length(offset));
      solver.setDrag(dragPoint, target, --dragFrames > 0);
    }
    keepSubstepsValid(solver, o, r);
    r.substeps += solver.substepsPerFrame();
    r.maxSubstepsRun = std::max(r.maxSubstepsRun, solver.substepsPerFrame());
    solver.step();
    r.frames = frame + 1;
    const double d = maxDisplacement(solver);
    const double speed = maxSpeed(solver), limit = sim::runawaySpeedLimit(solver.settings(), r.diagonal);
    r.maxDisplacement = std::max(r.maxDisplacement, d);
    r.maxSpeedRatio = std::max(r.maxSpeedRatio, speed / limit);
    if (o.trace && o.statusEvery > 0 && frame % o.statusEvery == 0)
      *o.trace << "status " << frame << ": max displacement " << d << " m, max stretch " << solver.maxStretch()
               << ", " << solver.substepsPerFrame() << " substeps, max speed " << speed << " m/s (limit " << limit
               << "), kinetic " << solver.kineticEnergy() << " J, elastic " << solver.elasticEnergy() << " J\n";
    const bool runaway = !(d < INFINITY && speed <= limit);  // the watchdog's rule
    if (runaway && !o.watchdog) {
      r.firstBadFrame = frame;
      break;
    }
    if (o.watchdog && watchdog.check(solver)) {
      if (r.watchdogRestores++ == 0) r.firstRestoreFrame = frame, r.firstRestoreCause = watchdog.lastCause() + " after " + r.lastChange;
      if (o.trace) *o.trace << "frame " << frame << ": watchdog restored the state (" << watchdog.lastCause() << ")\n";
      if (maxDisplacement(solver) == INFINITY) {
        r.firstBadFrame = frame;
        break;
      }
    }
  }
  return r;
}

std::string describe(const SoakResult& r) {
  std::ostringstream s;
  s << r.frames << " frames, " << r.substeps << " substeps, " << r.settingsChanges << " slider changes ("
    << r.precomputes << " precomputes, " << r.rejectedChanges << " rejected over the substep budget or below the CFL count, "
    << r.manualBelowCfl << " manual counts overtaken by the CFL count), at most " << r.maxSubstepsRun
    << " substeps per frame, " << r.drags
    << " drags, max displacement " << r.maxDisplacement << " m (diagonal " << r.diagonal << " m), max speed "
    << r.maxSpeedRatio << " x the runaway limit, " << r.watchdogRestores << " watchdog restores"
    << (r.watchdogRestores > 0 ? " (first at frame " + std::to_string(r.firstRestoreFrame) + ": " + r.firstRestoreCause + ")" : "")
    << ": "
    << (r.ok() ? "finite" : "FAILED at frame " + std::to_string(r.firstBadFrame) + " after " + r.lastChange);
  return s.str();
}

}  // namespace mfem::test
