// Contacts (floor, sphere) and mouse drag of the CPU solver.
#include "sim/cpu/cpu_solver.h"

#include "lattice.h"

#include <gtest/gtest.h>

using namespace mfem::sim;
using namespace mfem::sim::cpu;

namespace {

Settings softCube() {
  Settings s;
  s.material = {5e4, 0.3, 1000.0, 2.0, 0.0};
  return s;
}

}  // namespace

TEST(CpuSolverContact, CubeRestsOnFloorWithoutPenetrating) {
  Settings s = softCube();
  s.floor = Floor{-0.1, 0.5};
  CpuSolver solver(mfem::test::latticeMesh({3, 3, 3}, {0.2, 0.2, 0.2}), s);
  for (int frame = 0; frame < 90; ++frame) {
    solver.step();
    for (const Vec3& x : solver.position()) ASSERT_GE(x.y, s.floor->y);
  }
  double lowest = 1.0;
  for (const Vec3& x : solver.position()) lowest = std::min(lowest, x.y);
  constexpr double kContact = 1e-3;  // m: the bottom layer lies on the plane, squeezed by < 1 mm
  EXPECT_NEAR(lowest, s.floor->y, kContact);
}

TEST(CpuSolverContact, FloorFrictionSlowsSliding) {
  auto slide = [](double friction) {
    Settings s = softCube();
    s.material.damping = 0.0;
    s.floor = Floor{0.0, friction};
    CpuSolver solver(mfem::test::latticeMesh({3, 3, 3}, {0.2, 0.2, 0.2}), s);
    solver.setState(solver.position(), std::vector<Vec3>(solver.position().size(), Vec3(1.0, 0.0, 0.0)));
    for (int frame = 0; frame < 30; ++frame) solver.step();
    return solver.position()[0].x;
  };
  const double frictionless = slide(0.0), rough = slide(1.0);
  constexpr double kDistance = 0.4;  // m: 0.5 s at 1 m/s slides ~0.5 m without friction
  EXPECT_GT(frictionless, kDistance);
  EXPECT_LT(rough, 0.5 * frictionless);
}

TEST(CpuSolverContact, SphereKeepsPointsOutside) {
  Settings s = softCube();
  s.sphere = Sphere{Vec3(0.1, -0.3, 0.1), 0.2};
  CpuSolver solver(mfem::test::latticeMesh({3, 3, 3}, {0.2, 0.2, 0.2}), s);
  for (int frame = 0; frame < 40; ++frame) {
    solver.step();
    for (const Vec3& x : solver.position())
      ASSERT_GE(glm::length(x - s.sphere->center), s.sphere->radius * (1 - 1e-12));
  }
}

TEST(CpuSolverContact, DragPullsPointAndNeighbourhoodTowardTarget) {
  Settings s = softCube();
  s.gravity = Vec3(0.0);
  s.drag = true;
  CpuSolver solver(mfem::test::latticeMesh({3, 3, 3}, {0.2, 0.2, 0.2}), s);
  const Vec3 target = solver.position()[26] + Vec3(0.0, 0.3, 0.0);
  solver.setDrag(26, target, true);
  for (int frame = 0; frame < 30; ++frame) solver.step();
  EXPECT_GT(solver.position()[26].y, solver.pointData().restPosition[26].y + 0.1);
  EXPECT_GT(solver.position()[25].y, solver.pointData().restPosition[25].y);  // a neighbour follows
  solver.setDrag(26, target, false);
  s.drag = false;
  solver.setSettings(s);
  EXPECT_NO_THROW(solver.setDrag(26, target, true));  // ignored while drag is disabled
  EXPECT_THROW(solver.setDrag(27, target, true), std::out_of_range);
}
