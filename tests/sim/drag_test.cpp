// The drag spring of the CPU solver (Settings::dragStiffness): the neighbourhood's weighted centroid
// is pulled, so a grab starts without a jump and the spring is conservative.
#include "sim/cpu/cpu_solver.h"
#include "sim/core/elasticity.h"
#include "mesh/load_mesh.h"
#include "sim/scene.h"

#include "lattice.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <filesystem>

using namespace mfem::sim;
using namespace mfem::sim::cpu;

namespace {

Settings freeBeam() {
  Settings s;
  s.material = {2e4, 0.3, 1000.0, 0.0, 0.0};  // undamped
  s.gravity = Vec3(0.0);
  s.fixed = {Box{Vec3(-1.0), Vec3(1.0, 1.0, 0.01)}};  // clamped at z = 0
  s.drag = true;
  s.dragStiffness = 400.0;
  return s;
}

// The drag weights and the weighted centroid exactly as Settings::dragStiffness defines them.
struct Neighbourhood {
  std::vector<std::pair<std::uint32_t, double>> weightedMass;  // (j, w_j m_j), p included
  double total = 0.0;
  Neighbourhood(const PointData& d, Kernel kernel, std::uint32_t p) {
    const double h = d.support[p], w0 = kernelWeight(kernel, 0.0, h);
    weightedMass.push_back({p, d.mass[p]});
    for (std::uint32_t e = d.neighbourOffset[p]; e < d.neighbourOffset[p + 1]; ++e) {
      const std::uint32_t j = d.neighbours[e];
      weightedMass.push_back({j, kernelWeight(kernel, glm::length(d.restPosition[j] - d.restPosition[p]), h) / w0 * d.mass[j]});
    }
    for (const auto& [j, wm] : weightedMass) total += wm;
  }
  Vec3 centroid(const std::vector<Vec3>& x) const {
    Vec3 c(0.0);
    for (const auto& [j, wm] : weightedMass) c += wm * x[j];
    return c / total;
  }
};

TEST(Drag, GrabStartsWithoutAJump) {
  Settings s = freeBeam();
  s.gravity = Vec3(0.0, -9.81, 0.0);  // a sagging beam: the centroid is not at the grabbed point
  CpuSolver solver(mfem::test::beamMesh(), s);
  for (int f = 0; f < 20; ++f) solver.step();
  const std::uint32_t p = 170;  // near the free tip
  const std::vector<Vec3> x0 = solver.position(), v0 = solver.velocity();
  const double dt = 1e-4;
  solver.substep(dt);
  const std::vector<Vec3> free = solver.velocity();
  solver.setState(x0, v0);
  solver.setDrag(p, x0[p], true);  // the mouse is where the point is
  solver.substep(dt);
  double worst = 0.0;
  for (std::size_t i = 0; i < free.size(); ++i) worst = std::max(worst, glm::length(solver.velocity()[i] - free[i]));
  EXPECT_LT(worst, 1e-12) << "grabbing a point where it is must not pull anything";
}

TEST(Drag, SpringIsConservative) {
  // Undamped, no gravity: kinetic + elastic + 1/2 k M_w |target + o - c|^2 stays constant (up to
  // leap-frog's bounded oscillation) while the tip is held 5 cm off.
  const Settings s = freeBeam();
  CpuSolver solver(mfem::test::beamMesh(), s);
  const std::uint32_t p = 170;
  const Neighbourhood hood(solver.pointData(), s.kernel, p);
  const Vec3 offset = hood.centroid(solver.position()) - solver.position()[p];
  const Vec3 target = solver.position()[p] + Vec3(0.05, 0.0, 0.0);
  const auto energy = [&] {
    const Vec3 stretch = target + offset - hood.centroid(solver.position());
    return solver.kineticEnergy() + solver.elasticEnergy() + 0.5 * s.dragStiffness * hood.total * glm::dot(stretch, stretch);
  };
  solver.setDrag(p, target, true);
  const double e0 = energy();
  ASSERT_GT(e0, 0.0);
  // A short step: the test is about the spring, and the kinetic energy of leap-frog's half-step
  // velocities swings by O(omega dt) in the stiff modes (hence 0.06 of the stable step).
  const double dt = 0.06 * solver.stableDt();
  double worst = 0.0, kineticMax = 0.0;
  for (int n = 0; n < 4000; ++n) {
    solver.substep(dt);
    worst = std::max(worst, std::abs(energy() - e0));
    kineticMax = std::max(kineticMax, solver.kineticEnergy());
  }
  EXPECT_GT(kineticMax, 0.3 * e0) << "the spring must have set the beam moving";
  // measured 0.46 %; pulling every neighbour by target - x_p instead grows 1.8 J to 1058 J here
  EXPECT_LT(worst, 0.01 * e0) << "energy drift of the held drag, J (initial " << e0 << " J)";
}

}  // namespace

TEST(Drag, PickRayGrabsTheNearestPointNearTheRay) {
  CpuSolver solver(mfem::test::beamMesh(), freeBeam());
  const auto& X = solver.pointData().restPosition;
  const std::uint32_t target = std::uint32_t(X.size() / 2);
  const Vec3 origin = X[target] + Vec3(0.0, 0.0, 5.0), down(0.0, 0.0, -1.0);
  solver.setPickRay(origin + Vec3(1e-4, 0.0, 0.0), down, true);  // press, just beside the point
  ASSERT_TRUE(solver.pickedPoint().has_value());
  // Nearest to the ray: every point at the same x, y lies on it too, so compare distances.
  const auto off = [&](std::uint32_t i) { return glm::length(Vec3(X[i].x, X[i].y, 0.0) - Vec3(X[target].x + 1e-4, X[target].y, 0.0)); };
  for (std::uint32_t i = 0; i < X.size(); ++i) EXPECT_GE(off(i) + 1e-12, off(*solver.pickedPoint()));
  solver.setPickRay(origin, down, false);  // release
  EXPECT_FALSE(solver.pickedPoint().has_value());
  const double far = 10.0 * kPickRadius * solver.pointData().meanEdge;
  solver.setPickRay(origin + Vec3(far, 0.0, 0.0), down, true);  // a press beside the body grabs nothing
  EXPECT_FALSE(solver.pickedPoint().has_value());
}

TEST(Drag, ResetReleasesTheGrabAndAHeldButtonGrabsAfresh) {
  // After a restart from rest the old grab's offset belongs to the deformed body: renewing it would pull
  // the rested point toward a target far away in one frame. reset() releases the grab; the button
  // still held grabs again from the rested body, and that grab starts without a jump.
  Settings s = freeBeam();
  CpuSolver solver(mfem::test::beamMesh(), s);
  const auto& X = solver.pointData().restPosition;
  const std::uint32_t tip = std::uint32_t(X.size() - 1);
  const Vec3 origin = X[tip] + Vec3(0.0, 5.0, 0.0), down(0.0, -1.0, 0.0);
  solver.setPickRay(origin, down, true);
  ASSERT_TRUE(solver.pickedPoint().has_value());
  for (int f = 0; f < 20; ++f) solver.setPickRay(origin + Vec3(0.1, 0.0, 0.0), down, true), solver.step();
  ASSERT_GT(glm::length(solver.position()[*solver.pickedPoint()] - X[*solver.pickedPoint()]), 0.02);
  solver.reset();
  EXPECT_FALSE(solver.pickedPoint().has_value());
  solver.setPickRay(origin, down, true);  // still held, through the rested tip: a fresh grab
  ASSERT_TRUE(solver.pickedPoint().has_value());  // a point on the ray (distance 0): its target is itself
  solver.step();
  for (std::size_t i = 0; i < X.size(); ++i)
    EXPECT_LT(glm::length(solver.velocity()[i]), 1e-9) << "point " << i << ": the fresh grab must not pull";
}

namespace {

// The soak's liver (spiky kernel, support 2.72, E = 722 Pa, k_drag = 20,000 s^-2, frame 0.05 s), the
// body of the hard-pull tests below.
struct SoftLiver {
  mfem::mesh::TetMesh mesh;
  Settings settings;
};

SoftLiver softLiver() {
  const auto scene = mfem::sim::loadScene(std::filesystem::path(MFEM_DATA_DIR) / "scenes" / "liver.json");
  Settings s = scene.settings;
  s.kernel = Kernel::Spiky;
  s.support = 2.72334;
  s.material = {721.544, 0.203244, 1280.76, 16.7646, 0.0, 0.0};
  s.dt = 0.0499684;
  return {mfem::mesh::loadMesh(scene.mesh), s};
}

// The hard pull's target: point 400 (low on the front of the right lobe) 5 cm from rest along x.
constexpr std::uint32_t kPulledPoint = 400;
Vec3 hardPullTarget(const CpuSolver& solver) { return solver.position()[kPulledPoint] + Vec3(0.05, 0.0, 0.0); }

// The fastest point's speed, m/s; not finite when any point's velocity is not (std::max alone would
// skip a NaN).
double fastestSpeed(const CpuSolver& solver) {
  double fastest = 0.0;
  for (const Vec3& v : solver.velocity()) {
    const double speed = glm::length(v);
    if (!std::isfinite(speed)) return speed;
    fastest = std::max(fastest, speed);
  }
  return fastest;
}

// The hard pull for one frame of `plan`: the fastest point's speed afterwards, m/s.
double hardPull(CpuSolver& solver, const SubstepPlan& plan) {
  solver.setDrag(kPulledPoint, hardPullTarget(solver), true);
  solver.step(plan);
  return fastestSpeed(solver);
}

}  // namespace

TEST(Drag, HardPullOnASoftBodyRePlansWithinTheFrame) {
  // The soft liver's point 400 pulled hard: the 9 substeps planned at rest go non-finite (the
  // control, with those 9 fixed). Re-planned after every substep it stays finite and runs more of them.
  const SoftLiver body = softLiver();
  CpuSolver adaptive(body.mesh, body.settings, 0);
  const SubstepPlan plan = adaptive.substepPlan();
  EXPECT_LT(hardPull(adaptive, plan), 100.0);  // m/s; measured 8.3 (32 substeps)
  EXPECT_GT(adaptive.substepsRun(), plan.count);
  Settings fixedCount = body.settings;
  fixedCount.substeps = plan.count;  // the same plan, not re-planned (manual counts never are)
  CpuSolver control(body.mesh, fixedCount, 0);
  const double controlSpeed = hardPull(control, control.substepPlan());
  EXPECT_FALSE(controlSpeed < 100.0) << "the control must blow up, else the case tests nothing: " << controlSpeed;
}

TEST(Drag, InFrameRePlanKeepsToTheFrameCap) {
  // The same hard pull under a cap a few substeps above the plan: the re-plan stops at the cap (the
  // frame simulates less time, slow motion) and the shorter substeps it ran stay finite.
  const SoftLiver body = softLiver();
  CpuSolver solver(body.mesh, body.settings, 0);
  const int uncapped = solver.substepPlan().count;
  const SubstepPlan plan = solver.substepPlan(uncapped + 5);
  ASSERT_EQ(plan.count, uncapped);
  EXPECT_EQ(plan.cap, uncapped + 5);
  EXPECT_LT(hardPull(solver, plan), 100.0);  // m/s
  EXPECT_EQ(solver.substepsRun(), plan.cap);  // uncapped it runs 32 (the test above)
}

TEST(Drag, HardPullHeldAndReleasedStaysBelowTheRunawayLimit) {
  // The same pull held for 60 frames and released for 60 under the automatic rule: the in-frame
  // guard keeps every frame finite and far below the watchdog's runaway speed (measured: 8.3 m/s in
  // the first frame, 20-36 substeps a frame). A guard at the plan's row measure of the substep's
  // start ran the first frame in 12 substeps to 33 m/s and went non-finite in the second
  // (docs/DESIGN.md section 2).
  const SoftLiver body = softLiver();
  CpuSolver solver(body.mesh, body.settings, 0);
  const Vec3 target = hardPullTarget(solver);
  const double limit = mfem::sim::runawaySpeedLimit(body.settings, solver.pointData().restDiagonal);
  double fastest = 0.0;
  for (int frame = 0; frame < 120; ++frame) {
    solver.setDrag(kPulledPoint, target, frame < 60);
    solver.step(solver.substepPlan());
    const double speed = fastestSpeed(solver);
    ASSERT_TRUE(std::isfinite(speed)) << "frame " << frame;
    fastest = std::max(fastest, speed);
  }
  EXPECT_LT(fastest, 0.1 * limit) << "m/s (the limit " << limit << ")";
}
