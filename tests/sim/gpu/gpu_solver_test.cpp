// GpuSolver over many substeps against the CPU reference (beam, liver), its variants, and
// automatic substepping of a stiff material.
#include "sim/gpu/gpu_solver.h"

#include "datasets.h"
#include "gl_fixture.h"
#include "gpu_test_support.h"
#include "sim/cpu/cpu_solver.h"
#include "mesh/generate_beam.h"
#include "mesh/load_mesh.h"
#include "sim/core/point_response.h"
#include "sim/core/stiffness_rows.h"
#include "sim/core/step_policy.h"
#include "sim/scene.h"

#include <filesystem>
#include <memory>
#include <string>

using mfem::sim::Settings;
using mfem::sim::gpu::GpuSolver;
namespace cpu = mfem::sim::cpu;

namespace {

// Runs both solvers `substeps` substeps of the CPU's stable dt; returns max |x_gpu - x_cpu| / diag.
double relativeDivergence(const mfem::mesh::TetMesh& mesh, const Settings& settings, int substeps,
                          double stabilizationScale = 1.0) {
  cpu::CpuSolver reference(mesh, settings, 1, false, stabilizationScale);
  GpuSolver gpu(mesh, settings, stabilizationScale);
  const double dt = reference.stableDt();
  for (int s = 0; s < substeps; ++s) {
    reference.substep(dt);
    gpu.substep(dt);
  }
  const std::vector<glm::dvec3> x = gpu.readPositions();
  EXPECT_TRUE(mfem::test::allFinite(x));
  EXPECT_GT(mfem::test::maxDisplacement(reference.position(), reference.pointData().restPosition),
            1e-3 * mfem::test::bboxDiagonal(reference.position()))
      << "the scene should move, or the comparison proves nothing";
  return mfem::test::maxDifference(x, reference.position()) / mfem::test::bboxDiagonal(reference.pointData().restPosition);
}

// float32 state against double over 500 substeps: rounding of ~1e-7 per step, accumulated in a
// damped, non-chaotic motion, stays orders of magnitude below this.
constexpr double kTrajectoryTolerance = 1e-4;  // of the bounding-box diagonal

// Soft tissue defaults, falling onto a floor just below the liver.
Settings liverSettings(const mfem::mesh::TetMesh& mesh) {
  Settings settings;
  double lowest = mesh.position[0].y;
  for (const glm::dvec3& p : mesh.position) lowest = std::min(lowest, p.y);
  settings.floor = mfem::sim::Floor{lowest - 0.002 * mfem::test::bboxDiagonal(mesh.position), 0.5};
  return settings;
}

// The tet stabilisation factors c the stabilised tests run (k = 2 c mu).
constexpr double kStabilizations[] = {0.7, 0.3};

}  // namespace

class GpuSolverTest : public mfem::test::GlTest {};

TEST_F(GpuSolverTest, BeamFollowsCpuFor500Substeps) {
  const double d = relativeDivergence(mfem::test::beamMesh(), mfem::test::cantileverSettings(), 500);
  EXPECT_LT(d, kTrajectoryTolerance);
  RecordProperty("beam_relative_difference", mfem::test::scientific(d));
}

TEST_F(GpuSolverTest, LiverFollowsCpuFor500Substeps) {
  MFEM_REQUIRE_SHARED("liver/liver.msh", path);
  const mfem::mesh::TetMesh mesh = mfem::mesh::loadMesh(path);
  const double d = relativeDivergence(mesh, liverSettings(mesh), 500);
  EXPECT_LT(d, kTrajectoryTolerance);
  RecordProperty("liver_relative_difference", mfem::test::scientific(d));
}

TEST_F(GpuSolverTest, StabilizedBeamFollowsCpuFor500Substeps) {
  for (double c : kStabilizations) {
    Settings settings = mfem::test::cantileverSettings();
    settings.material.stabilization = c;
    const double d = relativeDivergence(mfem::test::beamMesh(), settings, 500);
    EXPECT_LT(d, kTrajectoryTolerance) << "c = " << c;
    RecordProperty("beam_relative_difference_c" + std::to_string(int(10 * c)), mfem::test::scientific(d));
  }
}

TEST_F(GpuSolverTest, ScaledStabilizationFollowsCpuFor500Substeps) {
  // A coarsened simulation's tet term (PointData::stabilizationScale) reaches the GPU's k too.
  Settings settings = mfem::test::cantileverSettings();
  settings.material.stabilization = 0.7;
  const double d = relativeDivergence(mfem::test::beamMesh(), settings, 500, 0.4);
  EXPECT_LT(d, kTrajectoryTolerance);
  RecordProperty("beam_relative_difference", mfem::test::scientific(d));
}

TEST_F(GpuSolverTest, StabilizedLiverFollowsCpuFor500Substeps) {
  MFEM_REQUIRE_SHARED("liver/liver.msh", path);
  const mfem::mesh::TetMesh mesh = mfem::mesh::loadMesh(path);
  for (double c : kStabilizations) {
    Settings settings = liverSettings(mesh);
    settings.material.stabilization = c;
    const double d = relativeDivergence(mesh, settings, 500);
    EXPECT_LT(d, kTrajectoryTolerance) << "c = " << c;
    RecordProperty("liver_relative_difference_c" + std::to_string(int(10 * c)), mfem::test::scientific(d));
  }
}

TEST_F(GpuSolverTest, ConsistentIntegrationFollowsCpuFor500Substeps) {
  // The corrected MLS vectors reach the GPU through the same precompute (integration_correction.h).
  MFEM_REQUIRE_SHARED("liver/liver.msh", path);
  const mfem::mesh::TetMesh mesh = mfem::mesh::loadMesh(path);
  Settings settings = liverSettings(mesh);
  settings.integration = mfem::sim::Integration::Consistent;
  settings.material.stabilization = 0.05;
  const double d = relativeDivergence(mesh, settings, 500);
  EXPECT_LT(d, kTrajectoryTolerance);
  RecordProperty("liver_relative_difference", mfem::test::scientific(d));
}

TEST_F(GpuSolverTest, StabilizationSwitchedOnAndOffMatchesCpu) {
  // Half the rest stable step of the stiffest stage (c = 0.7): the bent beam's stretch (~1.1) lowers it.
  Settings settings = mfem::test::cantileverSettings();
  settings.material.stabilization = 0.7;
  const double dt = 0.5 * cpu::CpuSolver(mfem::test::beamMesh(), settings).stableDt();
  settings.material.stabilization = 0.0;
  cpu::CpuSolver reference(mfem::test::beamMesh(), settings);
  GpuSolver gpu(mfem::test::beamMesh(), settings);
  // Switched on after 200 unstabilised substeps the beam's tet differences hold ~400x its elastic
  // energy (the zero-energy modes the stabilisation exists for), a violent start that the two
  // precisions follow less closely; so it is switched on at rest and the last stage is off.
  for (double c : {0.7, 0.3, 0.0}) {  // on (the stabilised passes), a new k only, off (the plain passes)
    settings.material.stabilization = c;
    reference.setSettings(settings);
    gpu.setSettings(settings);
    gpu.setState(reference.position(), reference.velocity());  // each stage from the same state
    for (int s = 0; s < 200; ++s) {
      reference.substep(dt);
      gpu.substep(dt);
    }
    const std::vector<glm::dvec3> x = gpu.readPositions();
    ASSERT_TRUE(mfem::test::allFinite(x) && mfem::test::allFinite(reference.position())) << "c = " << c;
    const double d = mfem::test::maxDifference(x, reference.position()) /
                     mfem::test::bboxDiagonal(reference.pointData().restPosition);
    EXPECT_LT(d, kTrajectoryTolerance) << "c = " << c;
  }
}

TEST_F(GpuSolverTest, FloorVariantMatchesCpu) {
  for (bool floor : {false, true}) {
    Settings settings;
    settings.material.E = 1.0e6;
    if (floor) settings.floor = mfem::sim::Floor{-0.02, 0.5};
    const double d = relativeDivergence(mfem::test::beamMesh(), settings, 300);
    EXPECT_LT(d, kTrajectoryTolerance) << "floor " << floor;
  }
}

TEST_F(GpuSolverTest, SphereVariantMatchesCpu) {
  Settings settings;
  settings.material.E = 1.0e6;
  settings.sphere = mfem::sim::Sphere{{0.15, -0.12, 0.5}, 0.13};
  EXPECT_LT(relativeDivergence(mfem::test::beamMesh(), settings, 300), kTrajectoryTolerance);
}

TEST_F(GpuSolverTest, KernelVariantsMatchCpu) {
  for (mfem::sim::Kernel k : {mfem::sim::Kernel::Normal, mfem::sim::Kernel::Spiky, mfem::sim::Kernel::Blobby}) {
    Settings settings = mfem::test::cantileverSettings();
    settings.kernel = k;
    EXPECT_LT(relativeDivergence(mfem::test::beamMesh(), settings, 200), kTrajectoryTolerance)
        << "kernel " << int(k);
  }
}

TEST_F(GpuSolverTest, StiffMaterialStaysFiniteWithAutomaticSubsteps) {
  Settings settings = mfem::test::cantileverSettings();
  settings.material.E = 1.0e9;
  settings.material.nu = 0.49;
  settings.dt = 1.0 / 60.0;
  settings.substeps = 0;
  GpuSolver gpu(mfem::test::beamMesh(), settings);
  EXPECT_GT(gpu.substepsPerFrame(), 100) << "E = 1 GPa needs many substeps per 1/60 s frame";
  double simulated = 0.0;
  while (simulated < 0.02) {
    gpu.step();
    simulated += settings.dt;
  }
  const std::vector<glm::dvec3> x = gpu.readPositions();
  ASSERT_TRUE(mfem::test::allFinite(x));
  // Static sag of this beam is 3 rho g L^4 / (2 E t^2) = 0.17 mm; the dynamic swing at most twice.
  constexpr double kMaxSag = 1e-3;  // m, 3x margin over the dynamic overshoot
  EXPECT_LT(mfem::test::maxDisplacement(x, gpu.pointData().restPosition), kMaxSag);
  EXPECT_EQ(gpu.watchdogEvents(), 0u) << gpu.watchdogCause();
}

TEST_F(GpuSolverTest, KvFarAboveEStaysFiniteWithAutomaticSubsteps) {
  // kv = 1e9 Pa on E = 1e6 Pa: the volume term dominates the P-wave modulus, so automatic substeps
  // must count it (sim::pWaveModulus); the CPU and GPU share the rule.
  Settings settings = mfem::test::cantileverSettings();
  settings.material.kv = 1.0e9;
  settings.material.damping = 0.0;
  settings.substeps = 0;
  GpuSolver gpu(mfem::test::beamMesh(), settings);
  const cpu::CpuSolver reference(mfem::test::beamMesh(), settings);
  EXPECT_EQ(gpu.substepsPerFrame(), reference.substepsPerFrame());
  Settings withoutKv = settings;
  withoutKv.material.kv = 0.0;
  EXPECT_GT(gpu.substepsPerFrame(), 10 * cpu::CpuSolver(mfem::test::beamMesh(), withoutKv).substepsPerFrame());
  for (int frame = 0; frame < 2; ++frame) gpu.step();
  EXPECT_TRUE(mfem::test::allFinite(gpu.readPositions()));
  EXPECT_TRUE(mfem::test::allFinite(gpu.readVelocities()));
}

TEST_F(GpuSolverTest, SetSettingsMatchesCpu) {
  Settings settings = mfem::test::cantileverSettings();
  cpu::CpuSolver reference(mfem::test::beamMesh(), settings);
  GpuSolver gpu(mfem::test::beamMesh(), settings);
  // A third of the stable step: the floor contact below is a
  // discontinuity where float and double part ways, and a longer step lands 3x deeper into it.
  const double dt = reference.stableDt() / 3.0;
  auto run = [&](int substeps) {
    for (int s = 0; s < substeps; ++s) {
      reference.substep(dt);
      gpu.substep(dt);
    }
  };
  run(100);
  settings.kernel = mfem::sim::Kernel::Spiky;  // a new precompute: both restart from rest
  reference.setSettings(settings);
  gpu.setSettings(settings);
  constexpr double kFloatRounding = 1e-7;  // m: float32 spacing near 1 m is 6e-8
  EXPECT_LT(mfem::test::maxDisplacement(gpu.readPositions(), gpu.pointData().restPosition), kFloatRounding);
  EXPECT_EQ(mfem::test::maxDisplacement(reference.position(), reference.pointData().restPosition), 0.0);
  run(100);
  settings.material.density = 2000.0;        // masses only
  settings.floor = mfem::sim::Floor{-0.05, 0.3};  // a new FORCE variant
  settings.fixed.clear();                    // the clamp lets go: the beam falls onto the floor
  reference.setSettings(settings);
  gpu.setSettings(settings);
  run(300);
  const double d = mfem::test::maxDifference(gpu.readPositions(), reference.position()) /
                   mfem::test::bboxDiagonal(reference.pointData().restPosition);
  EXPECT_LT(d, kTrajectoryTolerance);
  double lowest = 1e9;
  for (const glm::dvec3& x : gpu.readPositions()) lowest = std::min(lowest, x.y);
  EXPECT_LT(lowest, -0.04) << "the released beam should have reached the floor";
  EXPECT_GE(lowest, -0.05 - 1e-6) << "and not gone through it";
}

TEST_F(GpuSolverTest, ResetRestoresRestState) {
  GpuSolver gpu(mfem::test::beamMesh(), mfem::test::cantileverSettings());
  for (int f = 0; f < 3; ++f) gpu.step();
  EXPECT_GT(mfem::test::maxDisplacement(gpu.readPositions(), gpu.pointData().restPosition), 1e-4);
  gpu.reset();
  constexpr double kFloatRounding = 1e-7;  // m: float32 spacing near 1 m is 6e-8
  EXPECT_LT(mfem::test::maxDisplacement(gpu.readPositions(), gpu.pointData().restPosition), kFloatRounding);
  EXPECT_EQ(mfem::test::maxDisplacement(gpu.readVelocities(), std::vector<glm::dvec3>(gpu.size())), 0.0);
}

TEST_F(GpuSolverTest, BodyAtRestStaysAtRest) {
  // A free 21 x 5 x 5 lattice beam (0.5 x 0.1 x 0.1 m, E = 1 MPa, nu = 0.4) with no gravity, damping
  // or constraints. With F from positions (sum (x_j - x_i) d_ij^T) float32 rounding makes F != I at
  // rest: kinetic energy grows from 9.6e-8 J at 1 s to 3.0e-5 J at 100 s. F = I + grad u gives F = I
  // exactly, so nothing may move at all: not a bit.
  // The tet stabilisation's F_t and Fbar_t are exactly I at rest too (u = 0).
  for (double c : {0.0, 0.7}) {
    Settings settings;
    settings.material = {1e6, 0.4, 1000.0, 0.0, 0.0};
    settings.material.stabilization = c;
    settings.gravity = glm::dvec3(0.0);
    const mfem::mesh::TetMesh mesh = mfem::test::latticeMesh({21, 5, 5}, {0.5, 0.1, 0.1});
    GpuSolver gpu(mesh, settings);
    for (int frame = 0; frame < 120; ++frame) gpu.step();  // 2 s (100 s: also exactly 0)
    const std::vector<glm::dvec3> x = gpu.readPositions(), v = gpu.readVelocities();
    std::vector<glm::dvec3> rest;  // what the GPU starts from: the float32 rest positions
    for (const glm::dvec3& X : gpu.pointData().restPosition) rest.push_back(glm::dvec3(glm::vec3(X)));
    EXPECT_EQ(mfem::test::maxDisplacement(x, rest), 0.0) << "c = " << c;
    EXPECT_EQ(mfem::test::maxDisplacement(v, std::vector<glm::dvec3>(v.size(), glm::dvec3(0.0))), 0.0) << "c = " << c;
  }
}

TEST_F(GpuSolverTest, ShippedScenesDoNotFoldAtTheDefaults) {
  // The folded-mesh meter after 2 s (120 frames) of beam.json and liver.json as shipped, on both
  // backends: 0 render tets inverted. The paper's formulation (c = 0) on the CPU is the control that
  // shows the meter can fail: the beam's saw-tooth folds dozens of tets by then.
  for (const char* name : {"beam.json", "liver.json"}) {
    const mfem::sim::Scene scene = mfem::sim::loadScene(mfem::test::projectDataDir() / "scenes" / name);
    const mfem::mesh::TetMesh mesh = mfem::mesh::loadMesh(scene.mesh);
    cpu::CpuSolver reference(mesh, scene.settings, 0);
    GpuSolver gpu(mesh, scene.settings);
    for (int f = 0; f < 120; ++f) {
      reference.step();
      gpu.step();
    }
    gpu.settleWatchdog();
    EXPECT_EQ(reference.invertedTets(), 0u) << name;
    ASSERT_TRUE(gpu.invertedTets().has_value()) << name;
    EXPECT_EQ(*gpu.invertedTets(), 0u) << name;
    EXPECT_EQ(gpu.watchdogEvents(), 0u) << name << ": " << gpu.watchdogCause();
    if (std::string(name) == "beam.json") {
      Settings paper = scene.settings;
      paper.material.stabilization = 0.0;
      cpu::CpuSolver control(mesh, paper, 0);
      for (int f = 0; f < 120; ++f) control.step();
      EXPECT_GT(control.invertedTets(), 10u) << "the paper's formulation folds the beam (67 of 450 measured)";
    }
  }
}

namespace {

// Drag.HardPullOnASoftBodyRePlansWithinTheFrame's case (tests/sim/drag_test.cpp): the soak's liver
// (spiky kernel, support 2.72, E = 722 Pa, k_drag = 20,000 s^-2, frame 0.05 s) pulled 5 cm from rest.
Settings hardPullSettings(const mfem::sim::Scene& scene) {
  Settings s = scene.settings;
  s.kernel = mfem::sim::Kernel::Spiky;
  s.support = 2.72334;
  s.material = {721.544, 0.203244, 1280.76, 16.7646, 0.0, 0.0};
  s.dt = 0.0499684;
  return s;
}

double fastest(const std::vector<glm::dvec3>& v) {
  double speed = 0.0;
  for (const glm::dvec3& u : v) speed = std::max(speed, glm::length(u));
  return speed;
}

}  // namespace

TEST_F(GpuSolverTest, HardPullOnASoftBodyStaysStableUnderTheSubstepClock) {
  // The stretch goes from 1 to ~3 within the first frame, so the plan made at rest is unstable by
  // its end. The substep clock shortens each substep to the stable step at its own STRAIN's stretch:
  // finite, slow, no watchdog event, and the frame simulates less than its time. The control, the
  // same plan as a manual count (never clocked), blows up within that frame.
  const mfem::sim::Scene scene = mfem::sim::loadScene(mfem::test::projectDataDir() / "scenes" / "liver.json");
  const mfem::mesh::TetMesh mesh = mfem::mesh::loadMesh(scene.mesh);
  const Settings s = hardPullSettings(scene);
  GpuSolver gpu(mesh, s);
  const glm::dvec3 target = gpu.readPositions()[400] + glm::dvec3(0.05, 0.0, 0.0);
  gpu.setDrag(400, target, true);
  const mfem::sim::SubstepPlan plan = gpu.substepPlan();
  gpu.step(plan);
  gpu.settleWatchdog();
  EXPECT_LT(gpu.lastSimulatedFraction(), 1.0) << "the clock must have shortened substeps, else the case tests nothing";
  EXPECT_GT(gpu.lastSimulatedFraction(), 0.0);
  RecordProperty("hard_pull_first_frame_fraction", mfem::test::scientific(gpu.lastSimulatedFraction()));
  double speed = fastest(gpu.readVelocities());
  for (int frame = 1; frame < 4; ++frame) {
    gpu.step(gpu.substepPlan());
    const std::vector<glm::dvec3> v = gpu.readVelocities();
    EXPECT_TRUE(mfem::test::allFinite(gpu.readPositions()) && mfem::test::allFinite(v)) << "frame " << frame;
    speed = std::max(speed, fastest(v));
  }
  gpu.settleWatchdog();
  EXPECT_LT(speed, 100.0);  // m/s
  EXPECT_EQ(gpu.watchdogEvents(), 0u) << gpu.watchdogCause();
  RecordProperty("hard_pull_fastest", mfem::test::scientific(speed));

  Settings fixedCount = s;
  fixedCount.substeps = plan.count;  // the same plan, not clocked (manual counts never are)
  GpuSolver control(mesh, fixedCount);
  control.setDrag(400, target, true);
  control.step(control.substepPlan());
  const std::vector<glm::dvec3> v = control.readVelocities();
  const bool blownUp = !mfem::test::allFinite(v) || !(fastest(v) < 100.0);
  control.settleWatchdog();
  EXPECT_TRUE(blownUp || control.watchdogEvents() > 0)
      << "the control must blow up, else the case tests nothing: " << fastest(v) << " m/s";
}

namespace {

constexpr mfem::sim::MaterialModel kModels[] = {mfem::sim::MaterialModel::StVK, mfem::sim::MaterialModel::NeoHookean,
                                                mfem::sim::MaterialModel::Corotated};

}  // namespace

TEST_F(GpuSolverTest, EveryMaterialModelFollowsCpuFor500Substeps) {
  // The cantilever (stabilised at the default c) under each model's STRAIN variant.
  for (mfem::sim::MaterialModel m : kModels) {
    Settings settings = mfem::test::cantileverSettings();
    settings.material.model = m;
    const double d = relativeDivergence(mfem::test::beamMesh(), settings, 500);
    EXPECT_LT(d, kTrajectoryTolerance) << "model " << int(m);
    RecordProperty("beam_relative_difference_model" + std::to_string(int(m)), mfem::test::scientific(d));
    std::printf("model %d: max |x_gpu - x_cpu| / diagonal after 500 substeps %.3e\n", int(m), d);
  }
}

TEST_F(GpuSolverTest, SwitchingTheMaterialModelKeepsTheStateAndMatchesCpu) {
  Settings settings = mfem::test::cantileverSettings();
  cpu::CpuSolver reference(mfem::test::beamMesh(), settings);
  GpuSolver gpu(mfem::test::beamMesh(), settings);
  const double dt = reference.stableDt();
  for (mfem::sim::MaterialModel m : {mfem::sim::MaterialModel::NeoHookean, mfem::sim::MaterialModel::Corotated,
                                     mfem::sim::MaterialModel::StVK}) {
    for (int s = 0; s < 150; ++s) {
      reference.substep(dt);
      gpu.substep(dt);
    }
    const std::vector<glm::dvec3> before = gpu.readPositions();
    settings.material.model = m;
    reference.setSettings(settings);
    gpu.setSettings(settings);
    EXPECT_EQ(gpu.readPositions(), before) << "a model switch must not restart (model " << int(m) << ")";
  }
  const double d = mfem::test::maxDifference(gpu.readPositions(), reference.position()) /
                   mfem::test::bboxDiagonal(reference.pointData().restPosition);
  EXPECT_LT(d, kTrajectoryTolerance);
}

TEST_F(GpuSolverTest, SubstepClockUsesEachModelsStiffening) {
  // One clocked substep of an over-long plan from an affinely stretched state (stretch exactly 1.5):
  // the clock's dt (FORCE's clockStep), read back as the frame's simulated fraction, is sim::inFrameStableDt of the
  // model's stiffening at that stretch (every point stretched alike: the guard's largest share, 1,
  // times it).
  for (mfem::sim::MaterialModel m : kModels) {
    Settings settings;
    settings.material.E = 1.0e6;
    settings.material.model = m;
    settings.material.damping = 0.0;
    settings.gravity = glm::dvec3(0.0);
    GpuSolver gpu(mfem::test::beamMesh(), settings);
    std::vector<glm::dvec3> x = gpu.pointData().restPosition;
    for (glm::dvec3& p : x) p *= 1.5;
    gpu.setState(x, std::vector<glm::dvec3>(x.size(), glm::dvec3(0.0)));
    const double expected =
        mfem::sim::inFrameStableDt(settings, gpu.stabilityScale(), mfem::sim::stretchStiffening(settings.material, 1.5));
    const mfem::sim::SubstepPlan plan{1, 4.0 * expected, 1};
    gpu.step(plan);
    gpu.settleWatchdog();
    constexpr double kFloat = 1e-4;  // the float twin of the same closed form, at a float stretch
    EXPECT_NEAR(gpu.lastSimulatedFraction() * plan.dt, expected, kFloat * expected) << "model " << int(m);
  }
}

TEST_F(GpuSolverTest, SubstepClockTakesTheRowsRiseWhereThePerPointBoundWouldShortenTheStep) {
  // One point of the shipped liver (its scene's settings, no gravity, undamped) pulled a mean edge
  // off its place: its own F and its neighbours' stretch, so the guard's per-point bound
  // (core::guardStiffening) is about the pulled point's s, while the rows' rise
  // (core::rowRiseStiffening at StepPolicy::rowRiseScale) is lower, since each row sums some 50
  // neighbourhoods and only a few of them stiffened. The clocked substep of an over-long plan must
  // take the rise's step (row_stiffening.comp's MFEM_GUARD_ROWS dispatch, sized by STRAIN), not the
  // per-point bound's. After setState no growth is counted (SubstepClock::forgetStretch), so both
  // are of the state's own stretch.
  const auto scene = mfem::sim::loadScene(std::filesystem::path(MFEM_DATA_DIR) / "scenes" / "liver.json");
  Settings settings = scene.settings;
  settings.material.damping = 0.0;
  settings.gravity = glm::dvec3(0.0);
  GpuSolver gpu(mfem::mesh::loadMesh(scene.mesh), settings);
  const mfem::sim::core::PointData& data = gpu.pointData();
  std::vector<glm::dvec3> x = data.restPosition;
  x[388].x += data.meanEdge;  // measured: per-point bound 35.4, rise 3.0
  gpu.setState(x, std::vector<glm::dvec3>(x.size(), glm::dvec3(0.0)));
  std::vector<double> s(x.size());
  for (std::uint32_t i = 0; i < x.size(); ++i)
    s[i] = mfem::sim::stretchStiffening(settings.material,
                                        mfem::sim::core::pointResponse(data, x, i, settings.material).stretch);
  const mfem::sim::core::StiffnessRows rows = mfem::sim::core::stiffnessRows(data, mfem::sim::core::fixedPoints(data, settings));
  const double gamma = mfem::sim::rowRiseScale(settings, gpu.stabilityScale(), rows.largest);
  const double riseR = mfem::sim::core::rowRiseStiffening(data, rows, s, gamma), pointR = mfem::sim::core::guardStiffening(rows, s);
  ASSERT_LT(riseR, 0.9 * pointR) << "the case must tell the rows' rise from the per-point bound";
  const double expected = mfem::sim::inFrameStableDt(settings, gpu.stabilityScale(), riseR);
  const mfem::sim::SubstepPlan plan{1, 4.0 * expected, 1};
  gpu.step(plan);
  gpu.settleWatchdog();
  constexpr double kFloat = 1e-3;  // the float gather of the same sums, at float stretches
  EXPECT_NEAR(gpu.lastSimulatedFraction() * plan.dt, expected, kFloat * expected)
      << "per-point bound's step " << mfem::sim::inFrameStableDt(settings, gpu.stabilityScale(), pointR);
}

namespace {

// REPORT section 4's block (25 cm, 216 points, E = 100 kPa, nu = 0.3, damping 2/s, no gravity) under
// `model`, deform applied to each rest position, released at rest.
template <class Deform>
std::unique_ptr<GpuSolver> releasedBlock(mfem::sim::MaterialModel model, double side, Deform deform) {
  Settings s;
  s.material = {1e5, 0.3, 1000.0, 2.0, 0.0};
  s.material.model = model;
  s.gravity = glm::dvec3(0.0);
  auto solver = std::make_unique<GpuSolver>(mfem::mesh::generateBeam(6, 6, 6, side, side, side), s);
  std::vector<glm::dvec3> x = solver->readPositions();
  for (glm::dvec3& p : x) deform(p);
  solver->setState(x, std::vector<glm::dvec3>(x.size(), glm::dvec3(0.0)));
  return solver;
}

// max_i |det F_i - 1| at the solver's current positions.
double worstVolumeChange(const GpuSolver& solver) {
  const std::vector<glm::dvec3> x = solver.readPositions();
  double worst = 0.0;
  for (std::uint32_t i = 0; i < solver.size(); ++i)
    worst = std::max(worst, std::abs(glm::determinant(mfem::sim::core::deformationGradient(solver.pointData(), x, i)) - 1.0));
  return worst;
}

}  // namespace

TEST_F(GpuSolverTest, ShortenedFrameIsHeldAcrossFrames) {
  // CpuSolver.ReSplitStepIsHeldAcrossFrames on the GPU path: the neo-Hookean block (REPORT section 4)
  // squeezed to a tenth of its height and released. The substep clock shortens the first frames'
  // substeps as it springs open; with every frame starting again at the plan's step it still had
  // |det F - 1| up to 1.3 at 5 s (105 of 216 points above 0.1). Held, it comes to rest.
  constexpr double kSide = 0.25, kCentre = 0.5 * kSide;
  const auto solver = releasedBlock(mfem::sim::MaterialModel::NeoHookean, kSide,
                                    [](glm::dvec3& p) { p.y = kCentre + 0.1 * (p.y - kCentre); });
  bool held = false;
  for (int frame = 0; frame < 300; ++frame) {
    solver->step();
    held = held || solver->substepsPerFrame() > solver->policy().substepsPerFrame(solver->stiffening());
  }
  EXPECT_TRUE(held) << "the clock should have shortened a frame and the plan held its count";
  constexpr double kRecovered = 0.1;  // REPORT section 4's criterion; measured 0.025 at 5 s
  EXPECT_LT(worstVolumeChange(*solver), kRecovered);
}

TEST_F(GpuSolverTest, ClockNeverLengthensAStepWithinTheFrame) {
  // REPORT section 4's corotated block (no volume term) folded in half (the half beyond the centre
  // mirrored through it) and released. The clock shortens its substeps as the fold springs open;
  // when a step could lengthen again within the frame as the state swung back, it followed every
  // fast oscillation and pumped energy into it: |det F - 1| up to 1.47 after 5 s (85 of 216 points
  // above 0.1), where the CPU's re-split, which only ever splits finer, came to rest.
  constexpr double kSide = 0.25, kCentre = 0.5 * kSide;
  const auto solver = releasedBlock(mfem::sim::MaterialModel::Corotated, kSide, [](glm::dvec3& p) {
    if (p.x > kCentre) p.x = 2.0 * kCentre - p.x;
  });
  double shortest = 1.0;
  for (int frame = 0; frame < 300; ++frame) {
    solver->step();
    shortest = std::min(shortest, solver->lastSimulatedFraction());
  }
  EXPECT_LT(shortest, 0.5) << "the clock should have shortened frames, or the case tests nothing";
  constexpr double kRecovered = 0.1;  // REPORT section 4's criterion; measured 0.018 at 5 s
  EXPECT_LT(worstVolumeChange(*solver), kRecovered);
}
