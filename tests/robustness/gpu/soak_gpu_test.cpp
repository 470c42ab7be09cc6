// The short GPU soak that CI runs: the CPU soak's 200 frames of random drags and slider changes on
// the liver, driven through the GPU solver and its watchdog (soak_gpu.h).
#include "gl_fixture.h"
#include "mesh/load_mesh.h"
#include "sim/scene.h"
#include "soak_gpu.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <vector>

namespace mfem::test {
namespace {

class SoakGpu : public GlTest {};

TEST_F(SoakGpu, LiverStaysFiniteUnderRandomDragsAndSliders) {
  const sim::Scene scene = sim::loadScene(std::filesystem::path(MFEM_DATA_DIR) / "scenes/liver.json");
  if (!std::filesystem::exists(scene.mesh)) GTEST_SKIP() << scene.mesh << " not generated yet";
  SoakOptions o;
  o.frames = 200;
  o.seed = 7;  // the CPU soak's sequence (soak_test.cpp)
  o.maxKvOverE = 1.0;
  o.maxSubstepsPerFrame = 8;
  const auto body = makeGpuSoakBody(mesh::loadMesh(scene.mesh), scene.settings);
  const SoakResult r = runSoak(*body, o);
  EXPECT_TRUE(r.ok()) << describe(r);
  EXPECT_EQ(r.frames, o.frames) << describe(r);
  EXPECT_GT(r.drags, 0) << describe(r);
  EXPECT_GT(r.settingsChanges, 0) << describe(r);
  EXPECT_GT(r.precomputes, 0) << "kernel/support changes must be exercised on the GPU too: " << describe(r);
  EXPECT_EQ(r.watchdogRestores, 0) << describe(r);
}

TEST_F(SoakGpu, RunawayIsRestoredByTheGpuWatchdog) {
  // As Soak.DetectsARunawayStateAndTheWatchdogRestoresIt: 1 substep where E = 1e9 needs hundreds.
  const sim::Scene scene = sim::loadScene(std::filesystem::path(MFEM_DATA_DIR) / "scenes/liver.json");
  if (!std::filesystem::exists(scene.mesh)) GTEST_SKIP() << scene.mesh << " not generated yet";
  const auto [unstable, o] = runawayCase(scene.settings, 40);
  const auto body = makeGpuSoakBody(mesh::loadMesh(scene.mesh), unstable);
  const SoakResult r = runSoak(*body, o);
  EXPECT_TRUE(r.ok()) << "every frame ends finite after the watchdog: " << describe(r);
  EXPECT_GT(r.watchdogRestores, 0) << describe(r);
}

TEST_F(SoakGpu, StiffnessJumpOfADraggedLiverStaysBelowTheRunawayLimit) {
  // The case behind the 20,000-frame soak's restore at frame 14,983 (seed 1, REPORT section 8): the
  // soft liver (E 13 kPa) dragged far from rest, then E raised 2.6e5-fold (the slider's top) with
  // the drag held, at the soak's other settings of that moment (spiky kernel, support 2.45,
  // neo-Hookean, nu 0.12). The snap sends the body at about c_p (1 km/s). At commit 331f1e1, with
  // every shell tet out of the tet term (core::buildShellPenalty), the motion grew within 110 frames
  // to 8,949 m/s here (and past the runaway limit in the soak); since the held step and the substep
  // clock (docs/DESIGN.md sections 2-3) it stays near 1 km/s under the same rule.
  const sim::Scene scene = sim::loadScene(std::filesystem::path(MFEM_DATA_DIR) / "scenes/liver.json");
  if (!std::filesystem::exists(scene.mesh)) GTEST_SKIP() << scene.mesh << " not generated yet";
  sim::Settings soft = scene.settings;
  soft.kernel = sim::Kernel::Spiky;
  soft.support = 2.45;
  soft.dt = 1.4e-4;
  soft.material = {13193.0, 0.1227, 4057.0, 21.88, 6.83e6, 0.4, sim::MaterialModel::NeoHookean};
  soft.drag = true;
  sim::Settings stiff = soft;
  stiff.material.E = 3.4886e9;
  const auto body = makeGpuSoakBody(mesh::loadMesh(scene.mesh), soft);
  const std::uint32_t point = 700;  // low on the liver's free end
  const double diagonal = body->restDiagonal();
  glm::dvec3 target = body->restPosition()[point];
  for (int frame = 0; frame < 60; ++frame) {  // pulled 0.65 diagonals sideways and down
    target += diagonal * glm::dvec3(0.01, -0.004, 0.0);
    body->setDrag(point, target, true);
    body->step(0);
  }
  ASSERT_GT(body->maxStretch(), 1.5) << "the drag must stretch the liver before the jump";
  body->setSettings(stiff);
  std::vector<glm::dvec3> x, v;
  double worst = 0.0;
  for (int frame = 0; frame < 110; ++frame) {
    body->setDrag(point, target, true);
    body->step(0);
    ASSERT_EQ(body->watchdog(), "") << "stiff frame " << frame;
    body->readState(x, v);
    for (const glm::dvec3& w : v) worst = std::max(worst, glm::length(w));
  }
  const double limit = sim::runawaySpeedLimit(stiff, diagonal);
  EXPECT_LT(worst, 0.5 * limit) << "the snap stays a snap: " << worst << " m/s";
}

}  // namespace
}  // namespace mfem::test
