// Experiment 3: stability map over E x nu on the small beam (b20): the largest stable fixed dt of
// the explicit meshless step (bisection on C in dt = C a / c_p), beside the CFL estimate; whether
// automatic substepping at a 1/60 s frame stays stable and how many substeps it takes; the same
// frame step for the implicit FEM.
#include "bench/report_experiments.h"
#include "bench/report_plot.h"
#include "bench/report_runs.h"

#include <cmath>
#include <map>
#include <sstream>

namespace mfem::bench::report {
namespace {

constexpr double kFrameDt = 1.0 / 60.0;
constexpr double kDefaultC = 0.3;  // Settings::cflSafety, the solver's automatic-substep factor
// Stable = finite and energy bounded: with no damping the total energy H = KE + U_el + U_grav is
// conserved up to the integrator's bounded oscillation; a blow-up turns H into KE + U_el, so
// |H - H_0| must stay below this fraction of the largest KE + U_el seen (plus a floor of 1e-9 of
// M g L, so a run that barely moves does not divide noise by zero).
constexpr double kEnergyDriftFraction = 0.5;
constexpr double kEnergyFloor = 1e-9;
constexpr int kEnergyCheckEvery = 50;  // steps between energy checks (one costs ~one strain pass)

struct Limits {
  double duration;     // s simulated
  long maxSteps;       // whichever comes first: the automatic-substep check
  long maxTrialSteps;  // the same for each bisection trial (a blow-up above the limit takes far fewer)
  int bisections;      // after the bracket is found
};

Limits limits(const Context& ctx) {
  return ctx.quick ? Limits{0.25, 5000, 2000, 3} : Limits{1.0, 100000, 10000, 3};
}

double totalMass(const sim::cpu::CpuSolver& s) {
  double m = 0;
  for (double mi : s.pointData().mass) m += mi;
  return m;
}

// One stability trial of the meshless solver; steps of dt (substeps = 0 means dt is used as given).
bool meshlessStable(sim::cpu::CpuSolver& solver, double dt, double duration, long maxSteps, long& steps) {
  solver.reset();
  const double h0 = solver.kineticEnergy() + solver.elasticEnergy() + solver.gravityEnergy();
  const double floor = kEnergyFloor * totalMass(solver) * kBeamGravity * kBeamLength;
  const long n = std::min(maxSteps, long(std::ceil(duration / dt)));
  double scale = floor;
  for (steps = 1; steps <= n; ++steps) {
    solver.substep(dt);
    if (steps % kEnergyCheckEvery != 0 && steps != n) continue;
    const double ke = solver.kineticEnergy(), el = solver.elasticEnergy();
    const double h = ke + el + solver.gravityEnergy();
    if (!std::isfinite(h)) return false;
    scale = std::max(scale, ke + el);
    if (std::abs(h - h0) > kEnergyDriftFraction * scale + floor) return false;
  }
  return true;
}

struct Cell {
  double E = 0, nu = 0, cflDt = 0, maxDt = 0, maxC = 0;
  int autoSubsteps = 0;
  bool autoStable = false;
  double autoMsPerFrame = 0;
  bool femEulerStable = false, femNewmarkStable = false;
  double femEulerMs = 0, femNewmarkMs = 0;
};

// Largest stable C: bracket by doubling / halving from the default, then geometric bisection.
double largestStableC(sim::cpu::CpuSolver& solver, double a, double cp, const Limits& lim) {
  long steps = 0;
  auto stable = [&](double c) { return meshlessStable(solver, c * a / cp, lim.duration, lim.maxTrialSteps, steps); };
  double lo = kDefaultC, hi = kDefaultC;
  constexpr double kMinC = 0.3 / 64, kMaxC = 0.3 * 64;  // beyond these the cell is reported as a bound
  if (stable(kDefaultC)) {
    while (hi < kMaxC && stable(hi * 2)) hi *= 2;
    lo = hi;
    hi *= 2;
  } else {
    while (lo > kMinC && !stable(lo / 2)) lo /= 2;
    hi = lo;
    lo /= 2;
    if (lo < kMinC) return 0.0;
  }
  for (int i = 0; i < lim.bisections; ++i) {
    const double mid = std::sqrt(lo * hi);
    (stable(mid) ? lo : hi) = mid;
  }
  return lo;
}

bool femStable(const Beam& beam, double E, double nu, fem::Integrator integrator, const Limits& lim, double& msPerStep) {
  fem::Material m;
  m.youngModulus = E;
  m.poissonRatio = nu;
  m.density = kBeamDensity;
  fem::CorotatedFem fem(beam.mesh, m, beam.fixed, {0.0, 0.0, -kBeamGravity});
  const double h0 = fem.kineticEnergy() + fem.elasticEnergy() + fem.gravityPotential();
  double scale = 0.0;
  const long n = std::lround(lim.duration / kFrameDt);
  double wall = 0.0;
  bool ok = true;
  for (long s = 0; s < n && ok; ++s) {
    fem.step(kFrameDt, integrator);
    wall += fem.counters().lastStepMs;
    const double ke = fem.kineticEnergy(), el = fem.elasticEnergy(), h = ke + el + fem.gravityPotential();
    scale = std::max(scale, ke + el);
    // Implicit steps dissipate (backward Euler) or conserve (Newmark) energy: growth is instability.
    ok = std::isfinite(h) && h - h0 <= kEnergyDriftFraction * scale + 1e-12;
  }
  msPerStep = wall / double(n);
  return ok;
}

Cell runCell(const Beam& beam, double E, double nu, const Limits& lim) {
  sim::Settings s = beamSettings(beam, sim::Kernel::Normal, 2.0, 0.0);
  s.material.E = E;
  s.material.nu = nu;
  sim::cpu::CpuSolver solver(beam.mesh, s, 0);
  Cell c;
  c.E = E;
  c.nu = nu;
  c.cflDt = solver.stableDt();
  const double a = solver.pointData().minSpacing, cp = sim::pWaveSpeed(s.material);
  c.maxC = largestStableC(solver, a, cp, lim);
  c.maxDt = c.maxC * a / cp;
  // Automatic substeps at the frame step: n = ceil(frame dt / stableDt()), capped by maxSteps.
  c.autoSubsteps = solver.substepsPerFrame();
  const double sub = kFrameDt / c.autoSubsteps;
  long steps = 0;
  const auto t0 = std::chrono::steady_clock::now();
  c.autoStable = meshlessStable(solver, sub, lim.duration, lim.maxSteps, steps);
  c.autoMsPerFrame = 1e3 * secondsSince(t0) / double(steps) * c.autoSubsteps;
  c.femEulerStable = femStable(beam, E, nu, fem::Integrator::BackwardEuler, lim, c.femEulerMs);
  c.femNewmarkStable = femStable(beam, E, nu, fem::Integrator::Newmark, lim, c.femNewmarkMs);
  return c;
}


std::vector<double> youngsModuli(const Context& ctx) {
  if (ctx.quick) return {1e2, 1e6, 1e10};
  std::vector<double> e;
  for (int k = 2; k <= 10; ++k) e.push_back(std::pow(10.0, k));
  return e;
}

std::vector<double> poissonRatios(const Context& ctx) {
  if (ctx.quick) return {0.3, 0.499};
  return {0.0, 0.3, 0.45, 0.49, 0.499};
}

void plotMap(const Context& ctx, const std::vector<Cell>& cells) {
  Plot p;
  p.title = "Exp. 3: largest stable fixed dt of the explicit meshless step (b20 beam)";
  p.xLabel = "Young's modulus E (Pa)";
  p.yLabel = "dt (s)";
  std::map<double, Series> measured, estimate;
  for (const auto& c : cells) {
    auto& m = measured[c.nu];
    m.label = "measured, nu = " + num(c.nu);
    m.x.push_back(c.E);
    m.y.push_back(c.maxDt);
  }
  for (auto& [nu, s] : measured) p.series.push_back(s);
  for (const auto& c : cells)
    if (c.nu == cells.front().nu || c.nu == cells.back().nu) {
      auto& e = estimate[c.nu];
      e.label = "CFL estimate 0.3 a / c_p, nu = " + num(c.nu);
      e.dashed = true;
      e.markers = false;
      e.x.push_back(c.E);
      e.y.push_back(c.cflDt);
    }
  for (auto& [nu, s] : estimate) p.series.push_back(s);
  p.footer = footer(ctx, "b20, normal kernel, h = 2, no damping, stable = finite and |H - H0| <= 0.5 max(KE + U_el) over " +
                             num(limits(ctx).duration) + " s or " + num(double(limits(ctx).maxSteps)) + " steps");
  writePlot(ctx.outdir / "stability_dt.png", p);
}

std::string table(const std::vector<Cell>& cells) {
  std::ostringstream md;
  md << "| E (Pa) | nu | CFL estimate (s) | largest stable dt (s) | measured C | auto substeps / frame | auto stable | "
        "meshless ms / frame | FEM BE 1/60 stable | FEM BE ms / frame | FEM Newmark 1/60 stable | FEM Newmark ms / frame |\n"
        "|---:|---:|---:|---:|---:|---:|---|---:|---|---:|---|---:|\n";
  for (const auto& c : cells)
    md << "| " << num(c.E, 2) << " | " << num(c.nu) << " | " << num(c.cflDt, 3) << " | "
       << (c.maxC > 0 ? num(c.maxDt, 3) : "< " + num(0.3 / 64 * c.cflDt / 0.3, 2)) << " | " << num(c.maxC, 3) << " | "
       << c.autoSubsteps << " | " << (c.autoStable ? "yes" : "**no**") << " | " << num(c.autoMsPerFrame, 3) << " | "
       << (c.femEulerStable ? "yes" : "**no**") << " | " << num(c.femEulerMs, 3) << " | "
       << (c.femNewmarkStable ? "yes" : "**no**") << " | " << num(c.femNewmarkMs, 3) << " |\n";
  return md.str();
}

}  // namespace

std::string stabilityMap(const Context& ctx) {
  const Beam beam = loadBeam("b20");
  const Limits lim = limits(ctx);
  std::vector<Cell> cells;
  for (double nu : poissonRatios(ctx))
    for (double E : youngsModuli(ctx)) {
      cells.push_back(runCell(beam, E, nu, lim));
      const Cell& c = cells.back();
      progress(ctx, "exp3 E=" + num(E, 2) + " nu=" + num(nu) + ": C_max " + num(c.maxC, 3) + ", auto " +
                        std::to_string(c.autoSubsteps) + " substeps " + (c.autoStable ? "stable" : "UNSTABLE"));
    }
  std::vector<std::vector<std::string>> rows;
  for (const auto& c : cells)
    rows.push_back({num(c.E), num(c.nu), num(c.cflDt), num(c.maxDt), num(c.maxC), std::to_string(c.autoSubsteps),
                    c.autoStable ? "1" : "0", num(c.autoMsPerFrame), c.femEulerStable ? "1" : "0", num(c.femEulerMs),
                    c.femNewmarkStable ? "1" : "0", num(c.femNewmarkMs)});
  writeCsv(ctx.outdir / "stability_map.csv",
           {"E", "nu", "cfl_dt", "max_stable_dt", "max_C", "auto_substeps", "auto_stable", "meshless_ms_per_frame",
            "fem_be_stable", "fem_be_ms_per_frame", "fem_newmark_stable", "fem_newmark_ms_per_frame"},
           rows);
  plotMap(ctx, cells);
  std::ostringstream md;
  md << "## 3. Stability map\n\n"
     << "Small beam b20 (189 points), normal kernel, h = 2 x mean edge, no damping, gravity on from rest. A run is "
        "stable when every position stays finite and the total energy H = KE + U_el + U_grav drifts by at most "
     << num(kEnergyDriftFraction) << " of the largest KE + U_el seen (checked every " << kEnergyCheckEvery
     << " steps), over " << num(lim.duration) << " s simulated or " << lim.maxSteps
     << " steps, whichever comes first (each bisection trial at most " << lim.maxTrialSteps
     << " steps: a blow-up above the limit shows within far fewer). The largest stable fixed dt is found on C = dt c_p / a (a = smallest neighbour "
        "spacing, " << "c_p the P-wave speed): doubling or halving from C = 0.3 to bracket, then " << lim.bisections
     << " geometric bisections. 'auto' is the solver's automatic substepping at the 1/60 s frame (n = ceil(frame / "
        "(0.3 a / c_p))). The FEM columns run the implicit corotated FEM at dt = 1/60 for the same time; its ms / frame "
        "is one step. Meshless ms / frame is measured with both threads; anything above 16.7 ms is not interactive on "
        "this machine.\n\n"
     << table(cells) << "\n![stability](stability_dt.png)\n\nData: `stability_map.csv`.\n\n";
  return md.str();
}

}  // namespace mfem::bench::report
