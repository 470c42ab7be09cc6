#include "bench/report_runs.h"

#include "bench/report_common.h"
#include "bench/report_table.h"

#include <algorithm>
#include <array>
#include <chrono>
#include <cmath>
#include <limits>
#include <stdexcept>

namespace mfem::bench::report {
namespace {

using Clock = std::chrono::steady_clock;

bool finite(const glm::dvec3& v) { return std::isfinite(v.x) && std::isfinite(v.y) && std::isfinite(v.z); }

}  // namespace

Run runSampled(const std::function<void(long)>& advance, const std::function<glm::dvec3()>& tipU, double dt,
               double duration, double sampleEvery) {
  Run run;
  run.samples.push_back({0, 0.0, tipU(), 0.0});
  // Enough steps to reach `duration` (rounding to the nearest count could stop up to dt / 2 short).
  constexpr double kCountSlack = 1e-9;  // relative: a duration that is a whole number of steps stays so
  const long steps = std::max(1L, long(std::ceil(duration / dt * (1.0 - kCountSlack))));
  const long every = std::max(1L, std::lround(sampleEvery / dt));
  for (long done = 0; done < steps;) {
    const long batch = std::min(every, steps - done);
    const auto t0 = Clock::now();
    advance(batch);
    const double wall = secondsSince(t0);
    done += batch;
    run.wallS += wall;
    run.steps = done;
    run.simulatedS = double(done) * dt;
    const glm::dvec3 u = tipU();
    run.samples.push_back({done, run.simulatedS, u, 1e3 * wall / double(batch)});
    if (!finite(u)) {
      run.finite = false;
      break;
    }
  }
  return run;
}

Run runMeshless(sim::cpu::CpuSolver& solver, std::uint32_t tip, double dt, double duration, double sampleEvery) {
  const glm::dvec3 rest = solver.pointData().restPosition[tip];
  return runSampled([&](long n) { for (long i = 0; i < n; ++i) solver.substep(dt); },
                    [&] { return solver.position()[tip] - rest; }, dt, duration, sampleEvery);
}

Run runFem(fem::CorotatedFem& fem, std::uint32_t tip, fem::Integrator integrator, double dt, double duration,
           double sampleEvery) {
  return runSampled([&](long n) { for (long i = 0; i < n; ++i) fem.step(dt, integrator); },
                    [&] { return fem.displacement(tip); }, dt, duration, sampleEvery);
}

void writeTrajectory(const std::filesystem::path& file, const Run& run) {
  Table t({{"step"}, {"t"}, {"tip_ux"}, {"tip_uy"}, {"tip_uz"}, {"step_ms"}});
  for (const auto& s : run.samples) t.add({s.step, {s.t, 8}, {s.u.x, 8}, {s.u.y, 8}, {s.u.z, 8}, {s.stepMs, 4}});
  t.writeCsv(file);
}

double maxRelativeTipDifference(const Run& a, const Run& b) {
  double diff = -1.0, scale = 0.0;
  for (std::size_t i = 0, j = 0; i < a.samples.size() && j < b.samples.size();) {
    if (a.samples[i].step < b.samples[j].step) ++i;
    else if (b.samples[j].step < a.samples[i].step) ++j;
    else {
      diff = std::max(diff, std::abs(a.samples[i].u.z - b.samples[j].u.z));
      scale = std::max(scale, std::abs(b.samples[j].u.z));
      ++i, ++j;
    }
  }
  return diff >= 0.0 && scale > 0.0 ? diff / scale : std::numeric_limits<double>::quiet_NaN();
}

double tipUzAt(const Run& run, double t) {
  const auto& s = run.samples;
  if (s.empty()) return std::numeric_limits<double>::quiet_NaN();
  if (t <= s.front().t) return s.front().u.z;
  if (t >= s.back().t) return s.back().u.z;
  const auto hi = std::lower_bound(s.begin(), s.end(), t, [](const TipSample& a, double v) { return a.t < v; });
  const auto lo = hi - 1;
  const double w = (t - lo->t) / (hi->t - lo->t);
  return (1.0 - w) * lo->u.z + w * hi->u.z;
}

double relativeRmsError(const Run& run, const std::function<double(double)>& reference, double tEnd) {
  // Half a step of slack so a run whose last step lands just short of tEnd by round-off counts.
  constexpr double kEndSlack = 1e-9;
  if (!run.finite || run.simulatedS < tEnd - kEndSlack) return std::numeric_limits<double>::infinity();
  double err = 0.0, ref = 0.0;
  for (const auto& s : run.samples) {
    if (s.t <= 0.0 || s.t > tEnd + kEndSlack) continue;
    const double r = reference(s.t);
    err += (s.u.z - r) * (s.u.z - r);
    ref += r * r;
  }
  return ref > 0.0 ? std::sqrt(err / ref) : std::numeric_limits<double>::infinity();
}

double firstSwingFrequency(const Run& run) {
  const auto& s = run.samples;
  for (std::size_t i = 1; i + 1 < s.size(); ++i)
    if (s[i].u.z < s[i - 1].u.z && s[i].u.z <= s[i + 1].u.z) return 1.0 / (2.0 * s[i].t);
  return std::numeric_limits<double>::quiet_NaN();
}

double eulerBernoulliTipUz(double t, double sagM, double f1Hz) {
  constexpr std::array<double, 4> kBetaL = {1.87510407, 4.69409113, 7.85475744, 10.99554073};
  constexpr double kPi = 3.14159265358979323846;
  std::array<double, 4> weight{};
  double total = 0.0;
  for (std::size_t n = 0; n < kBetaL.size(); ++n) {
    const double b = kBetaL[n];
    const double sigma = (std::sinh(b) - std::sin(b)) / (std::cosh(b) + std::cos(b));
    weight[n] = 4.0 * sigma * (n % 2 == 0 ? 1.0 : -1.0) / std::pow(b, 5);
    total += weight[n];
  }
  double uz = 0.0;
  for (std::size_t n = 0; n < kBetaL.size(); ++n) {
    const double omega = 2.0 * kPi * f1Hz * (kBetaL[n] / kBetaL[0]) * (kBetaL[n] / kBetaL[0]);
    uz -= sagM * weight[n] / total * (1.0 - std::cos(omega * t));
  }
  return uz;
}

Settled settleMeshless(sim::cpu::CpuSolver& solver, std::uint32_t tip, double relTolerance, double maxTime) {
  const glm::dvec3 rest = solver.pointData().restPosition[tip];
  Settled out = settleFrames([&] { solver.step(); }, [&] { return solver.position()[tip] - rest; },
                             solver.settings().dt, relTolerance, maxTime);
  out.substepsPerFrame = solver.substepsPerFrame();
  return out;
}

Settled settleFrames(const std::function<void()>& frame, const std::function<glm::dvec3()>& tipU, double frameDt,
                     double relTolerance, double maxTime) {
  Settled out;
  double previous = 0.0;
  int quiet = 0;
  while (out.time < maxTime) {
    const auto t0 = Clock::now();
    frame();
    out.wallS += secondsSince(t0);
    out.time += frameDt;
    out.u = tipU();
    if (!finite(out.u)) {
      out.finite = false;
      break;
    }
    // Several quiet frames in a row, so a turning point of an oscillation does not count as rest.
    constexpr int kQuietFrames = 5;
    quiet = std::abs(out.u.z - previous) <= relTolerance * std::abs(out.u.z) ? quiet + 1 : 0;
    if (quiet >= kQuietFrames) {
      out.converged = true;
      break;
    }
    previous = out.u.z;
  }
  return out;
}

}  // namespace mfem::bench::report
