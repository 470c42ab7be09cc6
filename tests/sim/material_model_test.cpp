// The material models (Settings::material.model) through the CPU solver, each test run for every
// model: the patch test, force = -dE/dx, undamped energy, the shared rest spectrum, recovery from
// inversion (which StVK lacks), switching without a restart. Point-level checks of each P(F) are in
// elasticity_test.cpp (ModelResponse.*).
#include "sim/cpu/cpu_solver.h"
#include "sim/core/point_response.h"
#include "sim/core/rest_spectrum.h"

#include "energy_gradient.h"
#include "lattice.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <random>
#include <string>

using namespace mfem::sim;
using namespace mfem::sim::cpu;

namespace {

const char* modelName(MaterialModel m) {
  return m == MaterialModel::StVK ? "stvk" : m == MaterialModel::NeoHookean ? "neohookean" : "corotated";
}

Settings freeSettings(MaterialModel model, double c = 0.0) {
  Settings s;
  s.material = {1e5, 0.3, 1000.0, 0.0, 0.0, c, model};
  s.gravity = Vec3(0.0);
  return s;
}

double maxEntry(const Mat3& m) {
  double r = 0.0;
  for (int c = 0; c < 3; ++c)
    for (int k = 0; k < 3; ++k) r = std::max(r, std::abs(m[c][k]));
  return r;
}

const std::vector<Vec3> still(std::size_t n) { return std::vector<Vec3>(n, Vec3(0.0)); }

}  // namespace

class MaterialModels : public ::testing::TestWithParam<MaterialModel> {};

INSTANTIATE_TEST_SUITE_P(AllModels, MaterialModels,
                         ::testing::Values(MaterialModel::StVK, MaterialModel::NeoHookean, MaterialModel::Corotated),
                         [](const ::testing::TestParamInfo<MaterialModel>& info) { return std::string(modelName(info.param)); });

TEST_P(MaterialModels, PatchTestGivesExactGradientUniformStressAndBalancedInterior) {
  // x = A X + b (a 10 % stretch with shear and a rotation): every F is A, every stress the same, and
  // points deeper than 2 h inside (their own and their neighbours' neighbourhoods complete, so the
  // lattice's symmetry cancels each pair) feel no force.
  const auto mesh = mfem::test::latticeMesh({13, 13, 13}, {0.6, 0.6, 0.6});
  CpuSolver solver(mesh, freeSettings(GetParam(), 0.3));
  const PointData& d = solver.pointData();
  const Mat3 A = Mat3(Vec3(0.8, 0.6, 0.0), Vec3(-0.6, 0.8, 0.0), Vec3(0, 0, 1)) *
                 Mat3(Vec3(1.1, 0.05, -0.02), Vec3(0.03, 0.93, 0.04), Vec3(-0.05, 0.02, 1.07));
  std::vector<Vec3> x(d.size());
  for (std::size_t i = 0; i < x.size(); ++i) x[i] = A * d.restPosition[i] + Vec3(0.2, -0.1, 0.3);
  solver.setState(x, still(x.size()));
  const PointResponse first = pointResponse(d, x, 0, solver.settings().material);
  constexpr double kRoundOff = 1e-10;  // the MLS sums of ~40 terms, relative
  for (std::uint32_t i = 0; i < d.size(); ++i) {
    const PointResponse r = pointResponse(d, x, i, solver.settings().material);
    ASSERT_LT(maxEntry(r.F - A), kRoundOff) << i;
    ASSERT_LT(maxEntry(r.stress - first.stress), kRoundOff * maxEntry(first.stress)) << i;
  }
  ASSERT_GT(maxEntry(first.stress), 1e3);  // Pa: the stretch loads the lattice
  const auto f = solver.internalForces();
  double boundary = 0.0, interior = 0.0;
  const double h = d.support[0];
  for (std::uint32_t i = 0; i < d.size(); ++i) {
    const Vec3 X = d.restPosition[i];
    const double depth = std::min({X.x, X.y, X.z, 0.6 - X.x, 0.6 - X.y, 0.6 - X.z});
    double& worst = depth > 2.0 * h - 1e-9 ? interior : boundary;
    worst = std::max(worst, glm::length(f[i]));
  }
  ASSERT_GT(boundary, 0.0);
  EXPECT_LT(interior, kRoundOff * boundary) << "interior " << interior << " N against boundary " << boundary << " N";
}

TEST_P(MaterialModels, ForceIsMinusTheEnergyGradient) {
  // Central differences of elasticEnergy (model + kv + stabilisation) against internalForces, at a
  // 3 % deformation with jitter.
  Settings s = freeSettings(GetParam(), 0.5);
  s.material.kv = 5e4;
  CpuSolver solver(mfem::test::latticeMesh({3, 3, 4}, {0.2, 0.2, 0.3}), s);
  const auto x = mfem::test::deformedLattice(solver.pointData(), 0.03, 5, 0.3);
  mfem::test::expectForceIsMinusEnergyGradient(solver, x);
}

TEST_P(MaterialModels, RestSpectrumIsTheSameForEveryModel) {
  // The three share the Lamé tangent at rest (ModelResponse.AllModelsShareTheRestTangent), so the
  // discretised M^-1 K at rest, and omega_max, is one: RestSpectrum's cache ignores the model.
  Settings s = freeSettings(GetParam(), 0.3);
  s.material.kv = 2e4;
  const PointData d = initPointData(mfem::test::beamMesh(), s.kernel, s.support, s.material.density);
  Material stvk = s.material;
  stvk.model = MaterialModel::StVK;
  const double model = estimateRestSpectrum(d, s.material).omegaSquared, reference = estimateRestSpectrum(d, stvk).omegaSquared;
  constexpr double kRelative = 1e-6;  // central differences of 1e-6 mean edges: the quadratic terms cancel, cubic ~1e-12
  EXPECT_NEAR(model, reference, kRelative * reference);
  RecordProperty("omegaSquared", std::to_string(model));
}

TEST_P(MaterialModels, SwitchingTheModelKeepsTheState) {
  CpuSolver solver(mfem::test::beamMesh(), freeSettings(MaterialModel::StVK, 0.3));
  const auto x = mfem::test::deformedLattice(solver.pointData(), 0.01, 3, 0.2);
  solver.setState(x, still(x.size()));
  const std::size_t restarts = solver.restarts();
  Settings s = solver.settings();
  s.material.model = GetParam();
  EXPECT_FALSE(needsRestart(solver.settings(), s));
  solver.setSettings(s);
  EXPECT_EQ(solver.restarts(), restarts);
  EXPECT_EQ(solver.position(), x);
}

TEST_P(MaterialModels, UndampedBeamEnergyStaysBoundedAtTheAutomaticDt) {
  // CpuSolver.UndampedBeamEnergyStaysBoundedAtTheAutomaticDt for each model: the clamped beam bent
  // by 1 cm at the tip, undamped, 10,000 substeps of the automatic dt at the default safety, the
  // leap-frog energy 1/2 sum m v_{n-1/2} . v_{n+1/2} + U(x_n) against its start.
  Settings s = freeSettings(GetParam());
  s.fixed = {{Vec3(-1), Vec3(1, 1, 1e-6)}};
  CpuSolver solver(mfem::test::beamMesh(), s, 0);
  std::vector<Vec3> x = solver.pointData().restPosition;
  for (Vec3& p : x) p.y += 0.01 * p.z * p.z;
  solver.setState(x, still(x.size()));
  const double e0 = solver.elasticEnergy(), dt = solver.stableDt();
  ASSERT_GT(e0, 0.0);
  double worst = 0.0, last = 0.0;
  for (int k = 0; k < 10000; ++k) {
    const double U = solver.elasticEnergy();
    const std::vector<Vec3> before = solver.velocity();
    solver.substep(dt);
    double K = 0.0;
    for (std::size_t i = 0; i < before.size(); ++i) K += 0.5 * solver.pointData().mass[i] * glm::dot(before[i], solver.velocity()[i]);
    last = (K + U - e0) / e0;
    if (k > 0) worst = std::max(worst, std::abs(last));
  }
  constexpr double kWorst = 0.05;  // as the StVK test at the default safety (a wander, no growth)
  EXPECT_LT(worst, kWorst);
  RecordProperty("worstRelativeEnergyError", std::to_string(worst));
  RecordProperty("finalRelativeEnergyError", std::to_string(last));
  std::printf("%s: worst |H - H0| / H0 %.4f, final %.4f over 10000 substeps of %.3g s\n", modelName(GetParam()), worst,
              last, dt);
}

TEST_P(MaterialModels, StretchedBodyRecoilsWithoutBlowingUp) {
  // Released from 1.6 times its size about the centre, undamped, at the automatic substeps (the
  // rule's per-model stiffening): finite and bounded over 20 frames.
  CpuSolver solver(mfem::test::beamMesh(), freeSettings(GetParam()));
  std::vector<Vec3> x = solver.pointData().restPosition;
  Vec3 centre(0.0);
  for (const Vec3& p : x) centre += p / double(x.size());
  for (Vec3& p : x) p = centre + 1.6 * (p - centre);
  solver.setState(x, still(x.size()));
  const double energy = solver.elasticEnergy();  // all of it: the body starts still
  for (int frame = 0; frame < 20; ++frame) {
    solver.step();
    for (const Vec3& p : solver.position()) ASSERT_TRUE(std::isfinite(p.x + p.y + p.z)) << "frame " << frame;
  }
  constexpr double kMaxStretch = 20.0;  // a blow-up passes any bound within a frame or two
  EXPECT_LT(solver.maxStretch(), kMaxStretch);
  // Undamped, a stable run keeps its energy; the rule's measured runs gain at most 2.2x (in the first
  // frame's violent recoil), a per-point bound with F's own J alone 27x and growing.
  constexpr double kEnergyGrowth = 3.0;
  EXPECT_LT(solver.kineticEnergy() + solver.elasticEnergy(), kEnergyGrowth * energy);
}

TEST_P(MaterialModels, InvertedBodyRecoversExceptUnderStvk) {
  // A small lattice squashed through itself along z (x = diag(1, 1, -0.3) X about its centre: every
  // F inverted, every tet folded), then left to move, damped, at the automatic substeps. Neo-Hookean
  // and corotated push it back out (no folded tet after 1 s); StVK, whose energy cannot tell F from
  // its mirror image, heads for the mirror image and keeps most tets folded (119 of 135 measured).
  Settings s = freeSettings(GetParam());
  s.material.damping = 10.0;
  CpuSolver solver(mfem::test::latticeMesh({4, 4, 4}, {0.3, 0.3, 0.3}), s);
  std::vector<Vec3> x = solver.pointData().restPosition;
  for (Vec3& p : x) p.z = 0.15 - 0.3 * (p.z - 0.15);
  solver.setState(x, still(x.size()));
  ASSERT_EQ(solver.invertedTets(), solver.pointData().tets.size());
  for (int frame = 0; frame < 60; ++frame) solver.step();
  for (const Vec3& p : solver.position()) ASSERT_TRUE(std::isfinite(p.x + p.y + p.z));
  EXPECT_TRUE(std::isfinite(solver.elasticEnergy()));
  if (GetParam() == MaterialModel::StVK)
    EXPECT_GT(solver.invertedTets(), 3 * solver.pointData().tets.size() / 4) << "StVK was expected not to recover";
  else
    EXPECT_EQ(solver.invertedTets(), 0u);
  RecordProperty("invertedTetsAfter1s", std::to_string(solver.invertedTets()));
}

namespace {

// Stable = finite with |H - H0| below half the largest KE + U seen (the criterion of the report's
// stability trials, src/bench/report_stability_trial.h), over `steps` fixed substeps of dt from x0.
bool stableFrom(CpuSolver& solver, const std::vector<Vec3>& x0, double dt, int steps) {
  solver.setState(x0, still(x0.size()));
  const double h0 = solver.elasticEnergy();
  double scale = h0;
  for (int k = 0; k < steps; ++k) {
    solver.substep(dt);
    if (k % 25 != 24) continue;
    const double ke = solver.kineticEnergy(), u = solver.elasticEnergy();
    if (!std::isfinite(ke + u)) return false;
    scale = std::max(scale, ke + u);
    if (std::abs(ke + u - h0) > 0.5 * scale + 1e-9 * h0) return false;
  }
  return true;
}

// The largest stable fixed dt by bisection between a stable lo and an unstable hi.
double largestStableDt(CpuSolver& solver, const std::vector<Vec3>& x0, double lo, double hi, int steps) {
  for (int b = 0; b < 8; ++b) {
    const double mid = std::sqrt(lo * hi);
    (stableFrom(solver, x0, mid, steps) ? lo : hi) = mid;
  }
  return lo;
}

}  // namespace

// A measurement, not a check (run with --gtest_also_run_disabled_tests): the largest stable fixed dt
// of the free, undamped beam per model, from rest perturbed by 1e-3 mean edges and released from
// stretches of 1.3 and 1.6 about its centre, against the rule's limit (spectralSafety 1) at the
// start's stretch. Ratios >= 1: the rule is safe there. Run it by hand for the table (a DISABLED_ measurement).
TEST_P(MaterialModels, DISABLED_MeasureLargestStableDt) {
  CpuSolver solver(mfem::test::beamMesh(), freeSettings(GetParam(), 0.3), 0);
  const PointData& d = solver.pointData();
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  std::vector<Vec3> rest = d.restPosition;
  for (Vec3& p : rest) p += 1e-3 * d.meanEdge * Vec3(u(rng), u(rng), u(rng));
  Vec3 centre(0.0);
  for (const Vec3& p : d.restPosition) centre += p / double(d.size());
  for (double stretch : {1.0, 1.3, 1.6}) {
    std::vector<Vec3> x0 = rest;
    for (Vec3& p : x0) p = centre + stretch * (p - centre);
    solver.setState(x0, still(x0.size()));
    Settings limit = solver.settings();
    limit.spectralSafety = 1.0;
    const double rule = stableDt(limit, solver.stabilityScale(), solver.maxStretch());
    double lo = 0.25 * rule, hi = 4.0 * rule;
    while (!stableFrom(solver, x0, lo, 2000) && lo > 1e-3 * rule) lo *= 0.5;
    const double dtMax = largestStableDt(solver, x0, lo, hi, 2000);
    std::printf("%s stretch %.1f: largest stable dt %.4g s, rule limit %.4g s, ratio %.2f\n", modelName(GetParam()),
                stretch, dtMax, rule, dtMax / rule);
    RecordProperty("ratio_at_" + std::to_string(int(10 * stretch)), std::to_string(dtMax / rule));
  }
}
