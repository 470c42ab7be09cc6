// The short soak that CI runs: 200 frames of the liver with random drags and slider changes, and
// the soak's own detectors (CFL repair, runaway, watchdog) shown to work.
#include "mesh/load_mesh.h"
#include "sim/scene.h"
#include "soak.h"

#include <gtest/gtest.h>

#include <filesystem>

namespace mfem::test {
namespace {

// kv at most E in the random soak; the slider's 1e7 Pa top is tested on its own below.
constexpr double kMaxKvOverE = 1.0;

sim::Scene liverScene() { return sim::loadScene(std::filesystem::path(MFEM_DATA_DIR) / "scenes/liver.json"); }

TEST(Soak, LiverStaysFiniteUnderRandomDragsAndSliders) {
  const sim::Scene scene = liverScene();
  if (!std::filesystem::exists(scene.mesh)) GTEST_SKIP() << scene.mesh << " not generated yet";
  SoakOptions o;
  o.frames = 200;
  o.seed = 7;
  o.maxKvOverE = kMaxKvOverE;
  o.maxSubstepsPerFrame = 8;  // ~1600 substeps: a few seconds on one core, under ASan too
  const SoakResult r = runSoak(mesh::loadMesh(scene.mesh), scene.settings, o);
  EXPECT_TRUE(r.ok()) << describe(r);
  EXPECT_EQ(r.frames, o.frames) << describe(r);
  EXPECT_GT(r.drags, 0) << "the soak must exercise drags: " << describe(r);
  EXPECT_GT(r.settingsChanges, 0) << "the soak must exercise sliders: " << describe(r);
  EXPECT_GT(r.maxDisplacement, 0.0) << describe(r);
  EXPECT_EQ(r.watchdogRestores, 0) << "no frame came near the runaway limit: " << describe(r);
}

TEST(Soak, KvSliderAtMaximumStaysFinite) {
  // kv = 1e7 Pa on E = 3e4 Pa: the P-wave modulus is ~90x lambda + 2 mu, so auto substeps must
  // count kv (settings.h pWaveModulus); without it the state is inf in the first frame.
  const sim::Scene scene = liverScene();
  if (!std::filesystem::exists(scene.mesh)) GTEST_SKIP() << scene.mesh << " not generated yet";
  sim::Settings s = scene.settings;
  s.material.kv = 1e7;
  SoakOptions o;
  o.frames = 30;  // without kv in the CFL rule the state is inf in frame 0
  o.maxSubstepsPerFrame = 1000;  // whatever auto substeps asks for, no slider changes accepted below
  const SoakResult r = runSoak(mesh::loadMesh(scene.mesh), s, o);
  EXPECT_TRUE(r.ok()) << describe(r);
}

TEST(Soak, NeverRunsBelowTheCflCount) {
  // A manual count of 20, half the automatic count, blows the undamped liver up (see below);
  // the soak must switch it back to automatic before running it.
  const sim::Scene scene = liverScene();
  if (!std::filesystem::exists(scene.mesh)) GTEST_SKIP() << scene.mesh << " not generated yet";
  sim::Settings s = scene.settings;
  s.material.damping = 0.0;
  s.substeps = 20;
  SoakOptions o;
  o.frames = 10;
  o.maxSubstepsPerFrame = 1000;  // no start-up shortening of the frame dt: the automatic count stays ~45
  const SoakResult r = runSoak(mesh::loadMesh(scene.mesh), s, o);
  EXPECT_TRUE(r.ok()) << describe(r);
  EXPECT_EQ(r.manualBelowCfl, 1) << describe(r);
  EXPECT_GT(r.maxSubstepsRun, 20) << describe(r);
  EXPECT_EQ(r.watchdogRestores, 0) << describe(r);
  o.keepCfl = false;
  o.watchdog = false;  // strict
  EXPECT_FALSE(runSoak(mesh::loadMesh(scene.mesh), s, o).ok()) << "the repair above must have mattered";
}

TEST(Soak, FrameCapBindsEveryFrame) {
  // The viewer's cap (--max-substeps) binds the plan and the CPU's in-frame re-plan alike: past it
  // the frame runs in slow motion. kv at its maximum plans hundreds of substeps a frame.
  const sim::Scene scene = liverScene();
  if (!std::filesystem::exists(scene.mesh)) GTEST_SKIP() << scene.mesh << " not generated yet";
  sim::Settings s = scene.settings;
  s.material.kv = 1e7;
  SoakOptions o;
  o.frames = 20;
  o.maxSubstepsPerFrame = 1000;  // no start-up shortening of the frame dt
  o.frameCap = 12;
  const SoakResult capped = runSoak(mesh::loadMesh(scene.mesh), s, o);
  EXPECT_TRUE(capped.ok()) << describe(capped);
  EXPECT_EQ(capped.watchdogRestores, 0) << describe(capped);
  EXPECT_LE(capped.maxSubstepsExecuted, o.frameCap) << describe(capped);
  EXPECT_EQ(capped.maxSubstepsRun, o.frameCap) << describe(capped);
  o.frames = 1;
  o.frameCap = 0;
  const SoakResult free = runSoak(mesh::loadMesh(scene.mesh), s, o);
  EXPECT_GT(free.maxSubstepsExecuted, 12) << "the cap must have mattered: " << describe(free);
}

TEST(Soak, DetectsARunawayStateAndTheWatchdogRestoresIt) {
  // A manual substep count far below the CFL estimate must blow up: strict mode fails at the first
  // runaway frame, and with the watchdog (as in the viewer) every frame ends finite, restored.
  const sim::Scene scene = liverScene();
  if (!std::filesystem::exists(scene.mesh)) GTEST_SKIP() << scene.mesh << " not generated yet";
  auto [unstable, o] = runawayCase(scene.settings, 100);
  o.watchdog = false;
  const SoakResult strict = runSoak(mesh::loadMesh(scene.mesh), unstable, o);
  EXPECT_FALSE(strict.ok()) << describe(strict);
  EXPECT_LT(strict.firstBadFrame, o.frames);
  o.watchdog = true;
  const SoakResult guarded = runSoak(mesh::loadMesh(scene.mesh), unstable, o);
  EXPECT_TRUE(guarded.ok()) << describe(guarded);
  EXPECT_EQ(guarded.frames, o.frames);
  EXPECT_GT(guarded.watchdogRestores, 0) << describe(guarded);
  EXPECT_LE(guarded.firstRestoreFrame, strict.firstBadFrame) << describe(guarded);
  // caught by its speed, before any value is non-finite
  EXPECT_EQ(guarded.firstRestoreCause.find("speed above "), 0u) << describe(guarded);
}

}  // namespace
}  // namespace mfem::test
