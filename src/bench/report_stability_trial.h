#pragma once
// Stability trials of the explicit meshless step, shared by the stability map (b20 over E x nu)
// and the check of the automatic dt on real meshes (report_stability.cpp, report_stability_meshes.cpp).
#include "bench/report_table.h"
#include "sim/cpu/cpu_solver.h"

namespace mfem::bench::report {

// Stable = finite and energy bounded: the total energy H = KE + U_el + U_grav of a leap-frog run
// (KE from the two half-step velocities around x_n) is conserved when nothing dissipates, exactly
// for a linear system and up to a bounded wander otherwise; a blow-up turns H into KE + U_el,
// so |H - H_0| must stay below kEnergyDriftFraction of the largest KE + U_el seen (plus a floor of
// kEnergyFloor of the start energy, so a run that barely moves does not divide noise by zero).
inline constexpr double kEnergyDriftFraction = 0.5;
inline constexpr double kEnergyFloor = 1e-9;
inline constexpr int kEnergyCheckEvery = 25;  // steps between energy checks (one costs ~one strain pass)
// The start: rest plus a pseudo-random displacement of this many mean edges on every free point,
// which puts energy into every mode, the highest included, so a step above the limit shows within
// a few hundred steps instead of waiting for rounding to seed the unstable mode.
inline constexpr double kPerturbation = 1e-3;

// Resets the solver, perturbs it, and runs min(maxSteps, ceil(duration / dt)) substeps of dt
// (duration may be infinite: maxSteps then).
bool stableAt(sim::cpu::CpuSolver& solver, double dt, double duration, long maxSteps);

// The same start and criterion under automatic substepping as the viewer runs it: frame after frame
// of solver.substepPlan() (the count follows the state's stretch), until `duration` or maxSteps.
struct AutomaticRun {
  bool stable = true;
  double minStableDt = 0.0;  // the smallest dt the rule gave during the run (at rest: solver.stableDt()), s
  int maxSubsteps = 0;       // the most substeps one frame took
  long steps = 0;
};
AutomaticRun runAutomatic(sim::cpu::CpuSolver& solver, double duration, long maxSteps);

// The largest stable fixed dt near `start`: doubled (or halved) until the trial changes outcome, at
// most kMaxBracketSteps times, then `bisections` geometric bisections. dt is the largest stable step
// found; bounded = false when even the widest bracket did not change outcome (dt is then a bound).
struct StableLimit {
  double dt = 0.0;
  bool bounded = true;
  int trials = 0;
};
inline constexpr int kMaxBracketSteps = 6;
StableLimit largestStableDt(sim::cpu::CpuSolver& solver, double start, double duration, long maxSteps, int bisections);

// The largest stable dt (s) as the tables give it: num(maxDt) in the CSV; num(maxDt, 3) in the
// Markdown, after ">= " or "< " when it is only a bound (above or below the automatic dt autoDt).
Cell limitCell(double maxDt, bool bounded, double autoDt);

}  // namespace mfem::bench::report
