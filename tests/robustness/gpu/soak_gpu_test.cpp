// The short GPU soak that CI runs: the CPU soak's 200 frames of random drags and slider changes on
// the liver, driven through the GPU solver and its watchdog (soak_gpu.h).
#include "gl_fixture.h"
#include "mesh/load_mesh.h"
#include "sim/scene.h"
#include "soak_gpu.h"

#include <gtest/gtest.h>

#include <filesystem>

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

}  // namespace
}  // namespace mfem::test
