// The shipped scenes on their real meshes: the project's generated liver and the shared spx.
#include "sim/cpu/cpu_solver.h"
#include "sim/scene.h"

#include "datasets.h"
#include "mesh/generate_liver.h"
#include "mesh/load_mesh.h"

#include <gtest/gtest.h>

#include <cmath>

using namespace mfem::sim;
using namespace mfem::sim::cpu;

TEST(SceneDataset, LiverSceneFixesPartOfTheGeneratedLiver) {
  const Scene scene = loadScene(mfem::test::projectDataDir() / "scenes" / "liver.json");
  CpuSolver solver(mfem::mesh::generateLiver(), scene.settings, 0);
  const auto& fixed = solver.fixed();
  const std::size_t count = std::count(fixed.begin(), fixed.end(), 1);
  EXPECT_GT(count, 10u);                  // attached: a patch, not a point
  EXPECT_LT(count, fixed.size() / 4);     // most of the organ hangs free
  EXPECT_EQ(solver.pointData().isolated, 0u);
  RecordProperty("grownSupport", std::to_string(solver.pointData().grownSupport));
  RecordProperty("substeps", std::to_string(solver.substepsPerFrame()));
  for (int frame = 0; frame < 10; ++frame) solver.step();
  for (const Vec3& x : solver.position()) ASSERT_TRUE(std::isfinite(x.x + x.y + x.z));
}

TEST(SceneDataset, SpxDropFallsOntoFloor) {
  MFEM_REQUIRE_SHARED("spx/spx.vtk", spx);
  const Scene scene = loadScene(mfem::test::projectDataDir() / "scenes" / "spx-drop.json");
  ASSERT_EQ(std::filesystem::weakly_canonical(scene.mesh), std::filesystem::weakly_canonical(spx));
  CpuSolver solver(mfem::mesh::loadMesh(scene.mesh), scene.settings, 0);
  EXPECT_EQ(solver.pointData().isolated, 0u);
  RecordProperty("grownSupport", std::to_string(solver.pointData().grownSupport));
  RecordProperty("substeps", std::to_string(solver.substepsPerFrame()));
  const double before = solver.gravityEnergy();
  for (int frame = 0; frame < 5; ++frame) solver.step();
  EXPECT_LT(solver.gravityEnergy(), before);  // it falls
  for (const Vec3& x : solver.position()) ASSERT_GE(x.y, scene.settings.floor->y);
}

TEST(SceneDataset, SpxDropLandsWithoutFolding) {
  // The drop as shipped (corotated): 4 s through the fall, the impact at about 9 m/s and the rebound.
  // About 42 render tets fold in the impact (t = 1 s) and nearly all unfold again: how many are left
  // at 4 s depends on the trajectory, not on stability (fixed 6 or 9 substeps a frame leave 1, 12 or
  // 20 leave 25-26 of 12,936; since every shell tet left the tet term the automatic plan leaves 26, and
  // 2 at 15 s: docs/DESIGN.md section 2, Mixed shell tets). StVK is the control that shows the meter can fail here: its stress
  // softens under the impact's compression and a quarter of the tets fold (3,883 of 12,936 at 2 s).
  MFEM_REQUIRE_SHARED("spx/spx.vtk", spx);
  const Scene scene = loadScene(mfem::test::projectDataDir() / "scenes" / "spx-drop.json");
  const mfem::mesh::TetMesh mesh = mfem::mesh::loadMesh(scene.mesh);
  CpuSolver shipped(mesh, scene.settings, 0);
  for (int frame = 0; frame < 240; ++frame) shipped.step();
  const std::size_t recovered = mesh.tets.size() / 200;  // 0.5 %: the trajectories' spread, 2.5x over
  EXPECT_LE(shipped.invertedTets(), recovered);
  RecordProperty("invertedTetsAt4s", std::to_string(shipped.invertedTets()));
  EXPECT_EQ(shipped.watchdogEvents(), 0u);
  Settings stvk = scene.settings;
  stvk.material.model = MaterialModel::StVK;
  CpuSolver control(mesh, stvk, 0);
  for (int frame = 0; frame < 120; ++frame) control.step();
  EXPECT_GT(control.invertedTets(), 1000u);
}

TEST(SceneDataset, BeamSceneClampsTheZeroEnd) {
  const Scene scene = loadScene(mfem::test::projectDataDir() / "scenes" / "beam.json");
  if (!std::filesystem::exists(scene.mesh)) GTEST_SKIP() << scene.mesh << " not generated yet";
  CpuSolver solver(mfem::mesh::loadMesh(scene.mesh), scene.settings, 0);
  ASSERT_EQ(solver.pointData().size(), 176u);
  EXPECT_EQ(std::count(solver.fixed().begin(), solver.fixed().end(), 1), 16);  // the 4 x 4 end face
  EXPECT_GT(solver.substepsPerFrame(), 1);
}
