// The watchdog notices a poisoned or exploding GPU state without waiting and restores a finite one.
#include "sim/gpu/watchdog.h"

#include "gl_fixture.h"
#include "gpu_test_support.h"
#include "sim/gpu/gpu_solver.h"
#include "sim/cpu/cpu_solver.h"
#include "mesh/mesh_stats.h"
#include "sim/gpu/layout.h"

#include <limits>
#include <random>

using mfem::sim::gpu::GpuSolver;

namespace {

// Frames until the watchdog reports (glFinish between frames stands in for the frame time that
// lets the fence signal); the watchdog itself never waits.
bool runUntilEvent(GpuSolver& gpu, int maxFrames) {
  for (int f = 0; f < maxFrames && gpu.watchdogEvents() == 0; ++f) {
    gpu.step();
    glFinish();
  }
  return gpu.watchdogEvents() > 0;
}

void injectVelocity(GpuSolver& gpu, std::uint32_t point, float value) {
  const float v[4] = {value, value, value, 0.0f};
  glNamedBufferSubData(gpu.velocityBuffer().id(), GLintptr(point * sizeof(v)), sizeof(v), v);
}

}  // namespace

class WatchdogTest : public mfem::test::GlTest {};

TEST_F(WatchdogTest, NanVelocityIsDetectedAndStateRestored) {
  GpuSolver gpu(mfem::test::beamMesh(), mfem::test::cantileverSettings());
  for (int f = 0; f < 20; ++f) {  // long enough for a clean snapshot to be confirmed
    gpu.step();
    glFinish();
  }
  ASSERT_EQ(gpu.watchdogEvents(), 0u) << gpu.watchdogCause();
  injectVelocity(gpu, 100, std::numeric_limits<float>::quiet_NaN());
  ASSERT_TRUE(runUntilEvent(gpu, 10));
  EXPECT_NE(gpu.watchdogCause().find("non-finite"), std::string::npos) << gpu.watchdogCause();
  for (int f = 0; f < 3; ++f) gpu.step();
  const std::vector<glm::dvec3> x = gpu.readPositions();
  EXPECT_TRUE(mfem::test::allFinite(x));
  EXPECT_TRUE(mfem::test::allFinite(gpu.readVelocities()));
  EXPECT_LT(mfem::test::maxDisplacement(x, gpu.pointData().restPosition), 0.5)
      << "restored from a snapshot of the sagging beam, not somewhere far off";
  EXPECT_EQ(gpu.watchdogEvents(), 1u) << "one poisoning, one event";
}

TEST_F(WatchdogTest, SettleChecksTheCurrentStateAndRestoresItAtOnce) {
  GpuSolver gpu(mfem::test::beamMesh(), mfem::test::cantileverSettings());
  gpu.step();
  gpu.settleWatchdog();
  ASSERT_EQ(gpu.watchdogEvents(), 0u) << gpu.watchdogCause();
  injectVelocity(gpu, 100, std::numeric_limits<float>::quiet_NaN());
  gpu.settleWatchdog();  // no frame in between: settle itself must check the poisoned state
  EXPECT_EQ(gpu.watchdogEvents(), 1u);
  EXPECT_NE(gpu.watchdogCause().find("non-finite"), std::string::npos) << gpu.watchdogCause();
  EXPECT_TRUE(mfem::test::allFinite(gpu.readVelocities()));
  EXPECT_TRUE(mfem::test::allFinite(gpu.readPositions()));
}

TEST_F(WatchdogTest, ExcessiveSpeedIsDetected) {
  // A free beam translating rigidly above the speed limit: no strain, so it stays finite and fast,
  // and only the speed bound can flag it.
  mfem::sim::Settings settings;
  settings.gravity = glm::dvec3(0.0);
  GpuSolver gpu(mfem::test::beamMesh(), settings);
  const glm::dvec3 fast(0.0, 0.0, 1.5 * gpu.speedLimit());
  gpu.setState(gpu.pointData().restPosition, std::vector<glm::dvec3>(gpu.size(), fast));
  ASSERT_TRUE(runUntilEvent(gpu, 10));
  EXPECT_NE(gpu.watchdogCause().find("speed above"), std::string::npos) << gpu.watchdogCause();
  EXPECT_EQ(gpu.watchdogCause().find("non-finite"), std::string::npos) << gpu.watchdogCause();
  gpu.step();
  for (const glm::dvec3& v : gpu.readVelocities()) ASSERT_LT(glm::length(v), gpu.speedLimit());
}

TEST(WatchdogStatus, DescribesEveryCause) {
  namespace layout = mfem::sim::gpu::layout;
  EXPECT_EQ(mfem::sim::gpu::describeStatus(0, 1.0f), "");
  EXPECT_NE(mfem::sim::gpu::describeStatus(layout::kStatusNonFinite, 1.0f).find("non-finite"), std::string::npos);
  const std::string both = mfem::sim::gpu::describeStatus(layout::kStatusNonFinite | layout::kStatusTooFast, 3.0f);
  EXPECT_NE(both.find("speed above 3"), std::string::npos) << both;
}

TEST_F(WatchdogTest, MeasuresTheStretchTheCpuSolverMeasures) {
  // A non-uniformly stretched and sheared beam (no readback in the measurement: it arrives with
  // the status words). The GPU's stiffening (row_stiffening.comp) and so its substep count then
  // follow the state as the CPU's do.
  const mfem::sim::Settings settings = mfem::test::cantileverSettings();
  GpuSolver gpu(mfem::test::beamMesh(), settings);
  mfem::sim::cpu::CpuSolver cpu(mfem::test::beamMesh(), settings);
  EXPECT_EQ(gpu.maxStretch(), 1.0) << "nothing measured yet";
  std::vector<glm::dvec3> x = gpu.pointData().restPosition;
  for (glm::dvec3& p : x) p = glm::dvec3(1.8 * p.x + 0.3 * p.z, p.y, p.z * (1.0 + 0.4 * p.z));
  const std::vector<glm::dvec3> v(x.size(), glm::dvec3(0.0));
  gpu.setState(x, v);
  cpu.setState(x, v);
  gpu.settleWatchdog();
  ASSERT_EQ(gpu.watchdogEvents(), 0u) << gpu.watchdogCause();
  ASSERT_GT(cpu.maxStretch(), 1.5);
  constexpr double kFloatTolerance = 1e-5;  // relative: float32 F and eigenvalue form
  EXPECT_NEAR(gpu.maxStretch(), cpu.maxStretch(), kFloatTolerance * cpu.maxStretch());
  ASSERT_GT(cpu.stiffening(), 1.5);
  EXPECT_LT(cpu.stiffening(), mfem::sim::stretchStiffening(settings.material, cpu.maxStretch()))
      << "non-uniform: below the worst point's";
  EXPECT_NEAR(gpu.stiffening(), cpu.stiffening(), 1e-4 * cpu.stiffening());
  EXPECT_EQ(gpu.substepsPerFrame(), cpu.substepsPerFrame());
  EXPECT_GT(gpu.substepsPerFrame(), mfem::sim::substepsPerFrame(settings, gpu.stabilityScale()));
  gpu.reset();
  EXPECT_EQ(gpu.maxStretch(), 1.0) << "reset forgets the measurement";
  EXPECT_EQ(gpu.stiffening(), 1.0);
}

TEST_F(WatchdogTest, FoldedMeshMeterCountsAsTheCpuDoes) {
  // A scrambled state (every point moved up to 0.4 mean edges at random): the GPU's count
  // (inverted.comp, with the watchdog's check) equals mesh::invertedTets of the same positions, and
  // is neither 0 nor all the tets. (A mirrored half is a bad probe: its tets at the mirror plane are
  // exactly flat in double and +-1 ulp in float.)
  GpuSolver gpu(mfem::test::beamMesh(), mfem::test::cantileverSettings());
  EXPECT_FALSE(gpu.invertedTets().has_value()) << "nothing is measured before the first check";
  std::vector<glm::dvec3> x = gpu.pointData().restPosition;
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> jitter(-0.4, 0.4);
  for (glm::dvec3& p : x) p += gpu.pointData().meanEdge * glm::dvec3(jitter(rng), jitter(rng), jitter(rng));
  gpu.setState(x, std::vector<glm::dvec3>(x.size(), glm::dvec3(0.0)));
  gpu.settleWatchdog();
  const std::size_t cpu = mfem::mesh::invertedTets(gpu.pointData().tets, x);
  ASSERT_GT(cpu, 0u);
  ASSERT_LT(cpu, gpu.pointData().tets.size());
  ASSERT_TRUE(gpu.invertedTets().has_value());
  EXPECT_EQ(*gpu.invertedTets(), cpu);
}
