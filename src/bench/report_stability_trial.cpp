#include "bench/report_stability_trial.h"

#include <algorithm>
#include <cmath>

namespace mfem::bench::report {

bool stableAt(sim::cpu::CpuSolver& solver, double dt, double duration, long maxSteps) {
  solver.reset();
  const auto& d = solver.pointData();
  std::vector<sim::cpu::Vec3> x = solver.position();
  for (std::size_t i = 0; i < x.size(); ++i)
    if (!solver.fixed()[i])
      x[i] += kPerturbation * d.meanEdge * glm::dvec3(std::sin(7.1 * double(i)), std::cos(11.3 * double(i)), std::sin(13.7 * double(i) + 1.0));
  solver.setState(x, std::vector<sim::cpu::Vec3>(x.size(), sim::cpu::Vec3(0.0)));
  // Leap-frog's own energy: 1/2 sum m v_{n-1/2} . v_{n+1/2} + U(x_n) is conserved exactly by a linear
  // system at any stable step, where 1/2 m v_{n+1/2}^2 + U swings by up to (omega dt / 2)^2 near the
  // limit (and would call stable steps unstable). Starting at rest, H_0 = U(x_0).
  const double h0 = solver.elasticEnergy() + solver.gravityEnergy();
  const double floor = kEnergyFloor * std::max(std::abs(h0), solver.elasticEnergy());
  const long n = std::min(maxSteps, long(std::ceil(duration / dt)));
  const auto& mass = solver.pointData().mass;
  double scale = floor;
  for (long step = 1; step <= n; ++step) {
    const bool check = step % kEnergyCheckEvery == 0 || step == n;
    if (!check) {
      solver.substep(dt);
      continue;
    }
    const double el = solver.elasticEnergy(), u = el + solver.gravityEnergy();
    const std::vector<sim::cpu::Vec3> before = solver.velocity();
    solver.substep(dt);
    double ke = 0.0;
    for (std::size_t i = 0; i < before.size(); ++i) ke += 0.5 * mass[i] * glm::dot(before[i], solver.velocity()[i]);
    const double h = ke + u;
    if (!std::isfinite(h)) return false;
    scale = std::max(scale, std::abs(ke) + el);
    if (std::abs(h - h0) > kEnergyDriftFraction * scale + floor) return false;
  }
  return true;
}

StableLimit largestStableDt(sim::cpu::CpuSolver& solver, double start, double duration, long maxSteps, int bisections) {
  StableLimit r;
  const auto stable = [&](double dt) {
    ++r.trials;
    return stableAt(solver, dt, duration, maxSteps);
  };
  double lo = start, hi = start;
  int k = 0;
  if (stable(start)) {
    while (k < kMaxBracketSteps && stable(hi * 2)) hi *= 2, ++k;
    lo = hi;
    hi *= 2;
  } else {
    while (k < kMaxBracketSteps && !stable(lo / 2)) lo /= 2, ++k;
    hi = lo;
    lo /= 2;
  }
  r.bounded = k < kMaxBracketSteps;
  if (r.bounded)
    for (int i = 0; i < bisections; ++i) {
      const double mid = std::sqrt(lo * hi);
      (stable(mid) ? lo : hi) = mid;
    }
  r.dt = lo;
  solver.reset();  // leave it at rest: a trial may have left it blown up
  return r;
}

}  // namespace mfem::bench::report
