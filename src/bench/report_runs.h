#pragma once
// Tip-trajectory runs of both solvers on a REFERENCE.md cantilever, their CSV form
// (step,t,tip_ux,tip_uy,tip_uz,step_ms) and the error measures the report uses.
#include "sim/cpu/cpu_solver.h"
#include "sim/fem/corotated_fem.h"

#include <glm/glm.hpp>

#include <cstdint>
#include <filesystem>
#include <functional>
#include <vector>

namespace mfem::bench::report {

struct TipSample {
  long step = 0;        // steps taken so far
  double t = 0.0;       // simulated time, s
  glm::dvec3 u{0.0};    // tip displacement x - X, m
  double stepMs = 0.0;  // mean wall time per step since the previous sample, ms
};

struct Run {
  std::vector<TipSample> samples;  // t = 0 first
  bool finite = true;              // false: stopped early on a non-finite tip position
  long steps = 0;
  double wallS = 0.0;              // wall time inside the step calls, s
  double simulatedS = 0.0;         // simulated time reached, s
  double wallPerSimulatedS() const { return simulatedS > 0 ? wallS / simulatedS : 0.0; }
  double msPerStep() const { return steps > 0 ? 1e3 * wallS / double(steps) : 0.0; }
};

// The shared stepping loop: advance(n) takes n steps of dt and returns once they are done (a GPU
// caller finishes its queue inside), tipU() reads the tip displacement (m). Steps until `duration`,
// a sample every `sampleEvery` s (rounded to whole steps, at least one); only advance() is timed.
Run runSampled(const std::function<void(long)>& advance, const std::function<glm::dvec3()>& tipU, double dt,
               double duration, double sampleEvery);

// Meshless: substeps of dt seconds, sampled as runSampled. Starts from the solver's current state at t = 0.
Run runMeshless(sim::cpu::CpuSolver& solver, std::uint32_t tip, double dt, double duration, double sampleEvery);
// Corotated FEM: steps of dt with `integrator`, same sampling.
Run runFem(fem::CorotatedFem& fem, std::uint32_t tip, fem::Integrator integrator, double dt, double duration,
           double sampleEvery);

void writeTrajectory(const std::filesystem::path& file, const Run& run);

// max |a.u_z - b.u_z| over the samples both runs have at the same step, divided by max |b.u_z|
// (b is the reference); NaN when they share no sample.
double maxRelativeTipDifference(const Run& a, const Run& b);

// Linear interpolation of tip u_z at time t (clamped to the sampled range), m.
double tipUzAt(const Run& run, double t);
// sqrt(mean (u_z - ref(t))^2) / sqrt(mean ref(t)^2) over the samples with 0 < t <= tEnd;
// infinity for a run that is not finite or did not reach tEnd.
double relativeRmsError(const Run& run, const std::function<double(double)>& reference, double tEnd);

// Apparent first frequency, Hz: 1 / (2 t_min) with t_min the time of the first local minimum of tip
// u_z (the first bottom of the swing from rest); NaN when the run has none.
double firstSwingFrequency(const Run& run);

// Continuum reference for the tip u_z (m) of the beam released from rest under gravity at t = 0:
// the undamped Euler-Bernoulli modal series of a cantilever under a suddenly applied uniform load
// (first 4 modes, tip weights 4 sigma_n (-1)^(n+1) / (beta_n L)^5 normalised to sum 1), scaled to
// the static sag sagM (m) and first frequency f1Hz (higher modes at f1 (beta_n / beta_1)^2).
double eulerBernoulliTipUz(double t, double sagM, double f1Hz);

// Settle a damped meshless beam to rest, frame by frame (solver.step()): stop when the tip u_z
// changes by less than relTolerance * |u_z| in each of 5 consecutive frames, or at maxTime (s).
struct Settled {
  glm::dvec3 u{0.0};     // tip displacement, m
  double time = 0.0;     // simulated time needed, s
  double wallS = 0.0;
  bool converged = false;
  bool finite = true;
  int substepsPerFrame = 0;
};
Settled settleMeshless(sim::cpu::CpuSolver& solver, std::uint32_t tip, double relTolerance, double maxTime);
// The same rule for any solver: frame() advances one frame of frameDt s and returns once it is done
// (only frame() is timed), tipU() reads the tip displacement. substepsPerFrame is left 0.
Settled settleFrames(const std::function<void()>& frame, const std::function<glm::dvec3()>& tipU, double frameDt,
                     double relTolerance, double maxTime);

}  // namespace mfem::bench::report
