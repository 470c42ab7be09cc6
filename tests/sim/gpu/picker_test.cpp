// GPU picking finds the CPU's nearest point to the ray, and dragging pulls it (and matches the CPU
// reference's drag force).
#include "sim/gpu/picker.h"

#include "gl_fixture.h"
#include "gpu_test_support.h"
#include "sim/cpu/cpu_solver.h"
#include "sim/gpu/gpu_solver.h"
#include "sim/gpu/layout.h"

using mfem::sim::gpu::GpuSolver;

namespace {

// Nearest point to the ray by perpendicular distance, points in front of the origin only, in double.
std::uint32_t cpuNearest(const std::vector<glm::dvec3>& x, glm::dvec3 origin, glm::dvec3 direction) {
  direction = glm::normalize(direction);
  std::uint32_t best = mfem::sim::gpu::layout::kPickNone;
  double bestDistance = 1e300;
  for (std::uint32_t i = 0; i < x.size(); ++i) {
    const double t = glm::dot(x[i] - origin, direction);
    const double d = glm::length(x[i] - origin - t * direction);
    if (t > 0.0 && d < bestDistance) best = i, bestDistance = d;
  }
  return best;
}

mfem::sim::Settings dragSettings() {
  mfem::sim::Settings s = mfem::test::cantileverSettings();
  s.drag = true;
  return s;
}

}  // namespace

class Picking : public mfem::test::GlTest {};

TEST_F(Picking, FindsTheCpuNearestPoint) {
  GpuSolver gpu(mfem::test::beamMesh(), dragSettings());
  const std::vector<glm::dvec3> x = gpu.readPositions();
  const glm::dvec3 eye(1.5, 0.8, 2.0);
  // Rays towards several points, slightly off each, so the nearest point is unambiguous in float.
  for (std::uint32_t target : {175u, 90u, 37u, 12u}) {
    const glm::dvec3 direction = x[target] + glm::dvec3(0.01, -0.007, 0.004) - eye;
    const std::uint32_t expected = cpuNearest(x, eye, direction);
    gpu.setPickRay(eye, direction, true);
    gpu.step();
    EXPECT_EQ(gpu.readPickedPoint(), expected) << "ray towards " << target;
    gpu.setPickRay(eye, direction, false);
    gpu.reset();
  }
}

TEST_F(Picking, RayBesideTheBodyPicksNothing) {
  // The same radius as the CPU's (sim::kPickRadius mean edges): a ray passing 3 of them beside the
  // nearest point grabs nothing, one passing 1 of them beside it grabs that point.
  GpuSolver gpu(mfem::test::beamMesh(), dragSettings());
  const std::vector<glm::dvec3> x = gpu.readPositions();
  const double edge = gpu.pointData().meanEdge;
  double maxX = -1e9;
  std::uint32_t side = 0;
  for (std::uint32_t i = 0; i < x.size(); ++i)
    if (x[i].x > maxX) maxX = x[i].x, side = i;
  for (const double off : {3.0, 1.0}) {  // along -y, passing beside the +x face
    const glm::dvec3 origin(maxX + off * edge, 5.0, x[side].z);
    gpu.setPickRay(origin, {0.0, -1.0, 0.0}, true);
    gpu.step();
    const std::uint32_t picked = gpu.readPickedPoint();
    if (off > mfem::sim::kPickRadius) EXPECT_EQ(picked, mfem::sim::gpu::layout::kPickNone);
    else EXPECT_EQ(picked, cpuNearest(x, origin, {0.0, -1.0, 0.0}));
    gpu.setPickRay(origin, {0.0, -1.0, 0.0}, false);
    gpu.reset();
  }
}

TEST_F(Picking, RayMissingEverythingPicksNothing) {
  GpuSolver gpu(mfem::test::beamMesh(), dragSettings());
  gpu.setPickRay({0.0, 5.0, 0.0}, {0.0, 1.0, 0.0}, true);  // looking away: every point behind
  gpu.step();
  EXPECT_EQ(gpu.readPickedPoint(), mfem::sim::gpu::layout::kPickNone);
}

TEST_F(Picking, DraggingPullsThePickedPointTowardsTheRay) {
  mfem::sim::Settings settings = dragSettings();
  settings.gravity = glm::dvec3(0.0);
  settings.fixed.clear();  // a free beam: only the drag moves it
  GpuSolver gpu(mfem::test::beamMesh(), settings);
  const std::vector<glm::dvec3> rest = gpu.readPositions();
  const glm::dvec3 eye(0.15, 0.15, 3.0), tip(0.3, 0.3, 1.0);
  gpu.setPickRay(eye, tip - eye, true);
  gpu.step();
  const std::uint32_t picked = gpu.readPickedPoint();
  ASSERT_NE(picked, mfem::sim::gpu::layout::kPickNone);
  const double depth = glm::dot(rest[picked] - eye, glm::normalize(tip - eye));
  // Move the mouse: the new ray passes 0.2 m above the tip at the pick depth.
  const glm::dvec3 newDirection = glm::normalize(tip + glm::dvec3(0.0, 0.2, 0.0) - eye);
  const glm::dvec3 target = eye + newDirection * depth;
  const double before = glm::length(gpu.readPositions()[picked] - target);
  double after = before;  // closest approach: the 20 rad/s drag spring swings past the target
  for (int f = 0; f < 30; ++f) {
    gpu.setPickRay(eye, newDirection, true);
    gpu.step();
    after = std::min(after, glm::length(gpu.readPositions()[picked] - target));
  }
  EXPECT_LT(after, 0.5 * before) << "picked point " << picked << " moved from " << before << " to " << after;
}

TEST_F(Picking, DragForceMatchesCpu) {
  for (mfem::sim::Kernel k : {mfem::sim::Kernel::Normal, mfem::sim::Kernel::Blobby}) {
    mfem::sim::Settings settings = dragSettings();
    settings.kernel = k;
    mfem::sim::cpu::CpuSolver reference(mfem::test::beamMesh(), settings);
    GpuSolver gpu(mfem::test::beamMesh(), settings);
    const glm::dvec3 target(0.5, 0.6, 1.2);
    reference.setDrag(170, target, true);
    gpu.setDrag(170, target, true);
    const double dt = reference.stableDt();
    for (int s = 0; s < 200; ++s) {
      reference.substep(dt);
      gpu.substep(dt);
    }
    const double moved = glm::length(reference.position()[170] - reference.pointData().restPosition[170]);
    EXPECT_GT(moved, 0.01) << "the drag should move the point";
    // Same float-vs-double reasoning as GpuSolverTest's trajectory tolerance.
    constexpr double kTolerance = 1e-4;  // of the bounding-box diagonal
    EXPECT_LT(mfem::test::maxDifference(gpu.readPositions(), reference.position()),
              kTolerance * mfem::test::bboxDiagonal(reference.pointData().restPosition))
        << "kernel " << int(k);
  }
}

TEST_F(Picking, ResetReleasesTheGrabAndAHeldButtonGrabsAfresh) {
  // The viewer's case: the body restarts from rest (a kernel, support or c change) while the mouse
  // is held far from where the body rests. Renewing the old grab's offset and depth would yank the
  // rested point toward that ray; instead the held button grabs afresh from the rested body, and a ray
  // that passes nowhere near it grabs nothing.
  mfem::sim::Settings settings = dragSettings();
  settings.gravity = glm::dvec3(0.0);
  settings.material.E = 2e4;  // soft enough for the drag to move it centimetres in 20 frames
  GpuSolver gpu(mfem::test::beamMesh(), settings);
  const std::vector<glm::dvec3> rest = gpu.readPositions();
  const glm::dvec3 eye(0.3, 0.3, 3.0), down(0.0, 0.0, -1.0), away(0.0, 1.0, 0.0);  // the mouse moves 1 m
  gpu.setPickRay(eye, down, true);
  gpu.step();  // the pick runs in the frame the button goes down
  for (int f = 0; f < 20; ++f) {
    gpu.setPickRay(eye + away, down, true);
    gpu.step();
  }
  ASSERT_GT(mfem::test::maxDisplacement(gpu.readPositions(), rest), 0.01);
  gpu.reset();
  gpu.setPickRay(eye + away, down, true);  // still held, 1 m from the rested body
  gpu.step();
  double fastest = 0.0;
  for (const glm::dvec3& v : gpu.readVelocities()) fastest = std::max(fastest, glm::length(v));
  EXPECT_LT(fastest, 1e-6) << "m/s after one frame: nothing is within the pick radius of the ray";
}
