#include "bench/report_stability_trial.h"

#include "bench/report_common.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace mfem::bench::report {

namespace {

// Rest plus the pseudo-random displacement of kPerturbation mean edges on every free point.
void perturb(sim::cpu::CpuSolver& solver) {
  solver.reset();
  const auto& d = solver.pointData();
  std::vector<sim::core::Vec3> x = solver.position();
  for (std::size_t i = 0; i < x.size(); ++i)
    if (!solver.fixed()[i])
      x[i] += kPerturbation * d.meanEdge *
              glm::dvec3(std::sin(7.1 * double(i)), std::cos(11.3 * double(i)), std::sin(13.7 * double(i) + 1.0));
  solver.setState(x, std::vector<sim::core::Vec3>(x.size(), sim::core::Vec3(0.0)));
}

// Leap-frog's own energy: 1/2 sum m v_{n-1/2} . v_{n+1/2} + U(x_n) is conserved exactly by a linear
// system at any stable step, where 1/2 m v_{n+1/2}^2 + U swings by up to (omega dt / 2)^2 near the
// limit (and would call stable steps unstable). Starting at rest, H_0 = U(x_0).
class EnergyCheck {
 public:
  explicit EnergyCheck(const sim::cpu::CpuSolver& s)
      : h0_(s.elasticEnergy() + s.gravityEnergy()), floor_(kEnergyFloor * std::max(std::abs(h0_), s.elasticEnergy())),
        scale_(floor_) {}
  // One substep of dt with the energy bookkeeping; false once the run counts as unstable.
  bool checkedSubstep(sim::cpu::CpuSolver& s, double dt) {
    const double el = s.elasticEnergy(), u = el + s.gravityEnergy();
    const std::vector<sim::core::Vec3> before = s.velocity();
    s.substep(dt);
    double ke = 0.0;
    for (std::size_t i = 0; i < before.size(); ++i) ke += 0.5 * s.pointData().mass[i] * glm::dot(before[i], s.velocity()[i]);
    const double h = ke + u;
    if (!std::isfinite(h)) return false;
    scale_ = std::max(scale_, std::abs(ke) + el);
    return std::abs(h - h0_) <= kEnergyDriftFraction * scale_ + floor_;
  }

 private:
  double h0_, floor_, scale_;
};

}  // namespace

bool stableAt(sim::cpu::CpuSolver& solver, double dt, double duration, long maxSteps) {
  perturb(solver);
  EnergyCheck energy(solver);
  const double wanted = std::ceil(duration / dt);  // may be infinite: then maxSteps decides
  const long n = wanted >= double(maxSteps) ? maxSteps : long(wanted);
  for (long step = 1; step <= n; ++step) {
    if (step % kEnergyCheckEvery != 0 && step != n) solver.substep(dt);
    else if (!energy.checkedSubstep(solver, dt)) return false;
  }
  return true;
}

AutomaticRun runAutomatic(sim::cpu::CpuSolver& solver, double duration, long maxSteps) {
  perturb(solver);
  EnergyCheck energy(solver);
  AutomaticRun r;
  r.minStableDt = solver.stableDt();
  double t = 0.0;
  while (t < duration * (1.0 - 1e-9) && r.steps < maxSteps) {
    sim::SubstepPlan plan;
    try {
      plan = solver.substepPlan();
      r.minStableDt = std::min(r.minStableDt, solver.stableDt());
    } catch (const std::runtime_error&) {  // the rule refuses a non-finite state: it blew up
      return r.stable = false, r;
    }
    r.maxSubsteps = std::max(r.maxSubsteps, plan.count);
    for (int k = 0; k + 1 < plan.count; ++k) solver.substep(plan.dt);
    r.steps += plan.count;
    t += plan.count * plan.dt;
    if (!energy.checkedSubstep(solver, plan.dt)) return r.stable = false, r;  // once per frame
  }
  return r;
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

Cell limitCell(double maxDt, bool bounded, double autoDt) {
  return {num(maxDt), (bounded ? "" : maxDt > autoDt ? ">= " : "< ") + num(maxDt, 3)};
}

}  // namespace mfem::bench::report
