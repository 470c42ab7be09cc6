// Each pass of one substep against the double-precision CPU reference, and the variant prologue.
#include "sim/gpu/passes.h"

#include "datasets.h"
#include "gl_fixture.h"
#include "gpu_test_support.h"
#include "mesh/load_mesh.h"
#include "sim/cpu/cpu_solver.h"
#include "sim/core/point_response.h"
#include "sim/gpu/gpu_solver.h"
#include "sim/scene.h"

#include <cmath>
#include <random>

using mfem::sim::gpu::GpuSolver;
namespace cpu = mfem::sim::cpu;
namespace core = mfem::sim::core;

namespace {

// A smooth, large deformation of the rest state: rotation about x by 0.3 rad, 10% stretch along z,
// a bend, plus a little noise (so no two points see the same F).
std::vector<glm::dvec3> deformed(const std::vector<glm::dvec3>& rest) {
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> noise(-0.003, 0.003);
  std::vector<glm::dvec3> x(rest.size());
  const double c = std::cos(0.3), s = std::sin(0.3);
  for (std::size_t i = 0; i < rest.size(); ++i) {
    const glm::dvec3 p = rest[i];
    const glm::dvec3 bent(p.x + 0.1 * p.z * p.z, p.y, 1.1 * p.z);
    x[i] = glm::dvec3(bent.x, c * bent.y - s * bent.z, s * bent.y + c * bent.z) +
           glm::dvec3(noise(rng), noise(rng), noise(rng));
  }
  return x;
}

std::vector<glm::dmat3> cpuForceMatrices(const core::PointData& d, const std::vector<glm::dvec3>& x,
                                         const mfem::sim::Material& m) {
  std::vector<glm::dmat3> G(d.size());
  for (std::uint32_t i = 0; i < d.size(); ++i) G[i] = core::pointResponse(d, x, i, m).forceMatrix;
  return G;
}

double maxEntry(const glm::dmat3& m) {
  double r = 0.0;
  for (int c = 0; c < 3; ++c)
    for (int k = 0; k < 3; ++k) r = std::max(r, std::abs(m[c][k]));
  return r;
}

std::vector<float> readRaw(const mfem::gl::Buffer& b) {
  std::vector<float> v(std::size_t(b.size()) / sizeof(float));
  glGetNamedBufferSubData(b.id(), 0, b.size(), v.data());
  return v;
}

// The state after the same substep on both solvers: velocities within 1e-4 of the largest (float32
// forces are ~1e-5 relative, see StrainMatchesCpuForceMatrices, on velocities of ~1 m/s) and
// positions within 1e-6 m (float32 rounding of ~1 m coordinates, 6e-8, plus dt times the velocity error).
void expectSameSubstep(const GpuSolver& gpu, const mfem::sim::cpu::CpuSolver& cpuSolver) {
  const double dv = mfem::test::maxDifference(gpu.readVelocities(), cpuSolver.velocity());
  double vScale = 0.0;
  for (const glm::dvec3& w : cpuSolver.velocity()) vScale = std::max(vScale, glm::length(w));
  constexpr double kVelocityTolerance = 1e-4;
  EXPECT_LT(dv, kVelocityTolerance * vScale) << "max |v_gpu - v_cpu| = " << dv;
  constexpr double kPositionTolerance = 1e-6;
  EXPECT_LT(mfem::test::maxDifference(gpu.readPositions(), cpuSolver.position()), kPositionTolerance);
}

}  // namespace

class Passes : public mfem::test::GlTest {};

TEST_F(Passes, StrainMatchesCpuForceMatrices) {
  mfem::sim::Settings settings = mfem::test::cantileverSettings();
  settings.material.kv = 1.0e5;  // exercise the volume term too
  settings.material.stabilization = 0.0;  // STRAIN's G alone (StabilizedSubstepMatchesCpu checks G')
  GpuSolver gpu(mfem::test::beamMesh(), settings);
  const std::vector<glm::dvec3> x = deformed(gpu.pointData().restPosition);
  gpu.setState(x, std::vector<glm::dvec3>(x.size(), glm::dvec3(0.0)));
  gpu.substep(1e-5);
  const std::vector<glm::dmat3> G = gpu.readForceMatrices(), expected = cpuForceMatrices(gpu.pointData(), x, settings.material);
  double scale = 0.0, worst = 0.0;
  for (const glm::dmat3& g : expected) scale = std::max(scale, maxEntry(g));
  for (std::size_t i = 0; i < G.size(); ++i) worst = std::max(worst, maxEntry(G[i] - expected[i]));
  // float32 F from ~30 terms (rel. error ~1e-6) through F^T F - I at ~10% strain: ~1e-5 of max |G|.
  constexpr double kRelativeTolerance = 1e-4;
  EXPECT_LT(worst, kRelativeTolerance * scale) << "max |G_gpu - G_cpu| = " << worst << " of max |G| " << scale;
  RecordProperty("strain_max_relative_difference", mfem::test::scientific(worst / scale));
}

TEST_F(Passes, StrainMatchesCpuForEveryMaterialModel) {
  // G and the two model scalars (energy density, von Mises) of each model's STRAIN variant at the
  // large deformation, and the substep after it.
  for (mfem::sim::MaterialModel m : {mfem::sim::MaterialModel::StVK, mfem::sim::MaterialModel::NeoHookean,
                                     mfem::sim::MaterialModel::Corotated}) {
    mfem::sim::Settings settings = mfem::test::cantileverSettings();
    settings.material.kv = 1.0e5;
    settings.material.stabilization = 0.0;
    settings.material.model = m;
    cpu::CpuSolver cpuSolver(mfem::test::beamMesh(), settings);
    GpuSolver gpu(mfem::test::beamMesh(), settings);
    const std::vector<glm::dvec3> x = deformed(gpu.pointData().restPosition);
    std::vector<glm::dvec3> v(x.size(), glm::dvec3(0.0, 0.05, 0.0));
    cpuSolver.setState(x, v);
    gpu.setState(x, v);
    const double dt = cpuSolver.stableDt();
    cpuSolver.substep(dt);
    gpu.substep(dt);
    const std::vector<glm::dmat3> G = gpu.readForceMatrices(), expected = cpuForceMatrices(gpu.pointData(), x, settings.material);
    const std::vector<double> psi = gpu.readStrainEnergyDensity(), mises = gpu.readVonMises();
    double scale = 0.0, worst = 0.0, psiScale = 0.0, psiWorst = 0.0, misesScale = 0.0, misesWorst = 0.0;
    for (std::uint32_t i = 0; i < G.size(); ++i) {
      const core::PointResponse r = core::pointResponse(gpu.pointData(), x, i, settings.material);
      scale = std::max(scale, maxEntry(expected[i]));
      worst = std::max(worst, maxEntry(G[i] - expected[i]));
      psiScale = std::max(psiScale, r.energyDensity);
      psiWorst = std::max(psiWorst, std::abs(psi[i] - r.energyDensity));
      misesScale = std::max(misesScale, r.vonMises);
      misesWorst = std::max(misesWorst, std::abs(mises[i] - r.vonMises));
    }
    constexpr double kRelativeTolerance = 1e-4;  // as StrainMatchesCpuForceMatrices
    EXPECT_LT(worst, kRelativeTolerance * scale) << "model " << int(m);
    EXPECT_LT(psiWorst, kRelativeTolerance * psiScale) << "model " << int(m);
    EXPECT_LT(misesWorst, kRelativeTolerance * misesScale) << "model " << int(m);
    RecordProperty("strain_relative_difference_model" + std::to_string(int(m)), mfem::test::scientific(worst / scale));
    expectSameSubstep(gpu, cpuSolver);
  }
}

TEST_F(Passes, ForceMatchesOneCpuSubstep) {
  mfem::sim::Settings settings = mfem::test::cantileverSettings();
  cpu::CpuSolver cpuSolver(mfem::test::beamMesh(), settings);
  GpuSolver gpu(mfem::test::beamMesh(), settings);
  const std::vector<glm::dvec3> x = deformed(gpu.pointData().restPosition);
  std::vector<glm::dvec3> v(x.size());
  for (std::size_t i = 0; i < v.size(); ++i) v[i] = glm::dvec3(0.1 * std::sin(double(i)), 0.05, -0.02 * double(i % 5));
  cpuSolver.setState(x, v);
  gpu.setState(x, v);
  const double dt = cpuSolver.stableDt();
  cpuSolver.substep(dt);
  gpu.substep(dt);
  expectSameSubstep(gpu, cpuSolver);
}

TEST_F(Passes, StabilizedSubstepMatchesCpu) {
  mfem::sim::Settings settings = mfem::test::cantileverSettings();
  settings.material.stabilization = 0.7;
  cpu::CpuSolver cpuSolver(mfem::test::beamMesh(), settings);
  GpuSolver gpu(mfem::test::beamMesh(), settings);
  const core::PointData& d = gpu.pointData();
  const std::vector<glm::dvec3> x = deformed(d.restPosition);
  std::vector<glm::dvec3> v(x.size());
  for (std::size_t i = 0; i < v.size(); ++i) v[i] = glm::dvec3(0.1 * std::sin(double(i)), 0.05, -0.02 * double(i % 5));
  cpuSolver.setState(x, v);
  gpu.setState(x, v);
  const double dt = cpuSolver.stableDt();
  cpuSolver.substep(dt);
  gpu.substep(dt);

  // G' = G + k/4 sum VD_t of STABILIZE against the reference functions, at x.
  const double k = core::stabilizationModulus(settings.material, d);
  std::vector<glm::dmat3> expected(d.size()), F(d.size());
  for (std::uint32_t i = 0; i < d.size(); ++i) {
    const core::PointResponse r = core::pointResponse(d, x, i, settings.material);
    expected[i] = r.forceMatrix;
    F[i] = r.F;
  }
  std::vector<glm::dmat3> VD(d.tets.size());
  const std::vector<glm::dvec3> u = core::displacements(d, x);
  for (std::uint32_t t = 0; t < d.tets.size(); ++t) VD[t] = core::tetDifference(d, u, F, t);
  double stabilizationScale = 0.0;
  for (std::uint32_t p = 0; p < d.size(); ++p) {
    const glm::dmat3 s = core::stabilizationResponse(d, VD, p, k).forceMatrix;
    stabilizationScale = std::max(stabilizationScale, maxEntry(s));
    expected[p] += s;
  }
  ASSERT_GT(stabilizationScale, 0.0) << "the deformation should excite the stabilisation";
  const std::vector<glm::dmat3> G = gpu.readForceMatrices();
  double scale = 0.0, worst = 0.0;
  for (const glm::dmat3& g : expected) scale = std::max(scale, maxEntry(g));
  for (std::size_t i = 0; i < G.size(); ++i) worst = std::max(worst, maxEntry(G[i] - expected[i]));
  constexpr double kRelativeTolerance = 1e-4;  // as StrainMatchesCpuForceMatrices
  EXPECT_LT(worst, kRelativeTolerance * scale) << "max |G'_gpu - G'_cpu| = " << worst << " of max |G'| " << scale;
  RecordProperty("stabilized_max_relative_difference", mfem::test::scientific(worst / scale));

  // The energy density includes the stabilisation's share (CpuSolver's strain pass at x).
  const std::vector<double> psi = gpu.readStrainEnergyDensity();
  const std::vector<double>& psiCpu = cpuSolver.strainEnergyDensity();
  double psiScale = 0.0, psiWorst = 0.0;
  for (std::size_t i = 0; i < psi.size(); ++i) {
    psiScale = std::max(psiScale, std::abs(psiCpu[i]));
    psiWorst = std::max(psiWorst, std::abs(psi[i] - psiCpu[i]));
  }
  EXPECT_LT(psiWorst, kRelativeTolerance * psiScale) << "max |psi_gpu - psi_cpu| = " << psiWorst;

  // The substep itself, with the tet forces h_p (as ForceMatchesOneCpuSubstep).
  expectSameSubstep(gpu, cpuSolver);
}

class ShellFitPlacement : public Passes, public ::testing::WithParamInterface<mfem::sim::gpu::ShellFit> {};

TEST_P(ShellFitPlacement, ShellPenaltyMatchesCpuOnAOneTetThickPlate) {
  // Every tet of a one-cell-thick plate spans it, so its stabilisation is the shell penalty alone
  // (the fits in SHELL_FIT or inside STRAIN, then STABILIZE's gather): the stabilisation's share of
  // one substep's velocity change from rest (c = 0.7 less c = 0) and the energy density with the
  // penalty's share, GPU against CPU.
  mfem::sim::Settings settings = mfem::test::cantileverSettings();
  settings.fixed.clear();
  settings.gravity = glm::dvec3(0.0);
  const auto mesh = mfem::test::latticeMesh({7, 6, 2}, {0.6, 0.5, 0.08});
  std::vector<std::vector<glm::dvec3>> vCpu, vGpu;
  std::vector<double> psiCpu, psiGpu;
  for (double c : {0.0, 0.7}) {
    settings.material.stabilization = c;
    cpu::CpuSolver cpuSolver(mesh, settings);
    GpuSolver gpu(mesh, settings);
    gpu.setShellFit(GetParam());
    ASSERT_EQ(gpu.pointData().shellPoints.size(), gpu.size());
    if (c > 0.0) {
      ASSERT_EQ(gpu.shellFitInStrain(), GetParam() == mfem::sim::gpu::ShellFit::InStrain);
    }
    const std::vector<glm::dvec3> x = mfem::test::deformedLattice(gpu.pointData(), 0.01, 3, 1.0);
    const std::vector<glm::dvec3> still(x.size(), glm::dvec3(0.0));
    cpuSolver.setState(x, still);
    gpu.setState(x, still);
    const double dt = 1e-5;
    cpuSolver.substep(dt);
    gpu.substep(dt);
    vCpu.push_back(cpuSolver.velocity());
    vGpu.push_back(gpu.readVelocities());
    psiCpu = cpuSolver.strainEnergyDensity();
    psiGpu = gpu.readStrainEnergyDensity();
  }
  double scale = 0.0, total = 0.0, worst = 0.0;
  for (std::size_t i = 0; i < vCpu[0].size(); ++i) {
    const glm::dvec3 shellCpu = vCpu[1][i] - vCpu[0][i], shellGpu = vGpu[1][i] - vGpu[0][i];
    scale = std::max(scale, glm::length(shellCpu));
    total = std::max(total, glm::length(vCpu[1][i]));
    worst = std::max(worst, glm::length(shellGpu - shellCpu));
  }
  // The penalty's share is 2.7 % of the velocity change here (the MLS stress carries the rest), far
  // above the float32 noise of the two runs' difference (~1e-5 of the total).
  ASSERT_GT(scale, 0.01 * total) << "the state should load the shell penalty, or the test proves nothing";
  // float32 fits over ~30 stencil points through a 10 x 10 inverse: ~1e-4 of the penalty's share.
  constexpr double kRelativeTolerance = 1e-3;
  EXPECT_LT(worst, kRelativeTolerance * scale) << "max |dv_gpu - dv_cpu| = " << worst << " of " << scale;
  RecordProperty("shell_max_relative_difference", mfem::test::scientific(worst / scale));
  double psiScale = 0.0, psiWorst = 0.0;
  for (std::size_t i = 0; i < psiCpu.size(); ++i) {
    psiScale = std::max(psiScale, std::abs(psiCpu[i]));
    psiWorst = std::max(psiWorst, std::abs(psiGpu[i] - psiCpu[i]));
  }
  EXPECT_LT(psiWorst, kRelativeTolerance * psiScale) << "max |psi_gpu - psi_cpu| = " << psiWorst;
}

INSTANTIATE_TEST_SUITE_P(Both, ShellFitPlacement,
                         ::testing::Values(mfem::sim::gpu::ShellFit::Pass, mfem::sim::gpu::ShellFit::InStrain),
                         [](const auto& info) {
                           return info.param == mfem::sim::gpu::ShellFit::Pass ? "Pass" : "InStrain";
                         });

TEST_F(Passes, FewShellPointsFitInsideStrain) {
  // ShellFit::Auto: the shipped liver (8 shell points of 1,207) fits inside STRAIN, the plate (all
  // of them) in SHELL_FIT; and the liver's substep is the same both ways within float32 noise.
  const auto scene = mfem::sim::loadScene(mfem::test::projectDataDir() / "scenes" / "liver.json");
  GpuSolver inStrain(mfem::mesh::loadMesh(scene.mesh), scene.settings);
  ASSERT_GT(inStrain.pointData().shellPoints.size(), 0u);
  EXPECT_TRUE(inStrain.shellFitInStrain());
  GpuSolver pass(mfem::mesh::loadMesh(scene.mesh), scene.settings);
  pass.setShellFit(mfem::sim::gpu::ShellFit::Pass);
  EXPECT_FALSE(pass.shellFitInStrain());
  mfem::sim::Settings plate = mfem::test::cantileverSettings();
  plate.material.stabilization = 0.7;
  EXPECT_FALSE(GpuSolver(mfem::test::latticeMesh({7, 6, 2}, {0.6, 0.5, 0.08}), plate).shellFitInStrain());
  const std::vector<glm::dvec3> x = deformed(inStrain.pointData().restPosition);
  const std::vector<glm::dvec3> still(x.size(), glm::dvec3(0.0));
  inStrain.setState(x, still);
  pass.setState(x, still);
  const double dt = inStrain.stableDt();
  inStrain.substep(dt);
  pass.substep(dt);
  const std::vector<glm::dvec3> a = inStrain.readVelocities(), b = pass.readVelocities();
  double scale = 0.0, worst = 0.0;
  for (std::size_t i = 0; i < a.size(); ++i) {
    scale = std::max(scale, glm::length(b[i]));
    worst = std::max(worst, glm::length(a[i] - b[i]));
  }
  ASSERT_GT(scale, 0.0);
  EXPECT_LT(worst, 1e-5 * scale) << "max |dv_strain - dv_pass| = " << worst << " of " << scale;
}

TEST_F(Passes, AskingForTheEnergyLeavesTheMotionAlone) {
  // The energy's stabilisation share is added on request (TET + STABILIZE_ENERGY after a substep,
  // which rewrite G' and h): the next substeps must not see it, and the share must be there each time
  // it is asked for after a substep, and only then.
  mfem::sim::Settings settings = mfem::test::cantileverSettings();
  settings.material.stabilization = 0.7;
  GpuSolver asked(mfem::test::beamMesh(), settings), plain(mfem::test::beamMesh(), settings);
  const std::vector<glm::dvec3> x = deformed(asked.pointData().restPosition);
  const std::vector<glm::dvec3> v(x.size(), glm::dvec3(0.0));
  asked.setState(x, v);
  plain.setState(x, v);
  const double dt = asked.stableDt();
  cpu::CpuSolver reference(mfem::test::beamMesh(), settings);
  reference.setState(x, v);
  for (int s = 0; s < 3; ++s) {
    asked.substep(dt);
    plain.substep(dt);
    reference.substep(dt);
    const std::vector<double> first = asked.readStrainEnergyDensity(), again = asked.readStrainEnergyDensity();
    const std::vector<double>& expected = reference.strainEnergyDensity();
    double scale = 0.0, worst = 0.0, repeat = 0.0;
    for (std::size_t i = 0; i < first.size(); ++i) {
      scale = std::max(scale, std::abs(expected[i]));
      worst = std::max(worst, std::abs(first[i] - expected[i]));
      repeat = std::max(repeat, std::abs(again[i] - first[i]));
    }
    EXPECT_LT(worst, 1e-4 * scale) << "substep " << s;  // as StabilizedSubstepMatchesCpu
    EXPECT_EQ(repeat, 0.0) << "the share was added twice";
  }
  EXPECT_EQ(mfem::test::maxDifference(asked.readPositions(), plain.readPositions()), 0.0);
  EXPECT_EQ(mfem::test::maxDifference(asked.readVelocities(), plain.readVelocities()), 0.0);
}

TEST_F(Passes, EveryOutputElementIsWritten) {
  for (double c : {0.0, 0.7}) {  // without and with the tet stabilisation
    mfem::sim::Settings settings = mfem::test::cantileverSettings();
    settings.floor = mfem::sim::Floor{-0.5, 0.5};
    settings.drag = true;
    settings.material.stabilization = c;
    GpuSolver gpu(mfem::test::beamMesh(), settings);
    gpu.poisonOutputs();
    gpu.substep(1e-4);
    // After the swap the freshly written set is the read set.
    for (const mfem::gl::Buffer* b : {&gpu.forceMatrixBuffer(), &gpu.positionBuffer(), &gpu.velocityBuffer()}) {
      const std::vector<float> values = readRaw(*b);
      std::size_t nonFinite = 0;
      for (float f : values) nonFinite += std::isfinite(f) ? 0 : 1;
      EXPECT_EQ(values.size() % gpu.size(), 0u);
      EXPECT_EQ(nonFinite, 0u) << "elements left unwritten (NaN) of " << values.size() << ", c = " << c;
    }
  }
}

TEST_F(Passes, VariantWithoutFloorCompilesNoFloorCode) {
  mfem::sim::Settings settings;
  settings.material.stabilization = 0.0;  // the paper's formulation: no MFEM_STABILIZE
  const std::vector<mfem::gl::Define> none = mfem::sim::gpu::variantDefines(settings, false);
  ASSERT_EQ(none.size(), 1u);
  EXPECT_EQ(none[0].name, "MFEM_KERNEL_NORMAL");
  settings.floor = mfem::sim::Floor{};
  settings.kernel = mfem::sim::Kernel::Blobby;
  const std::vector<mfem::gl::Define> floor = mfem::sim::gpu::variantDefines(settings, true);
  EXPECT_EQ(floor.size(), 3u);
  settings.material.stabilization = 0.5;
  EXPECT_EQ(mfem::sim::gpu::variantDefines(settings, true).back().name, "MFEM_STABILIZE");
  const mfem::gl::Program without = mfem::gl::buildProgram({{GL_VERTEX_SHADER, "sim/force.vert"}}, none,
                                                           {"outPosition", "outVelocity"});
  const mfem::gl::Program with = mfem::gl::buildProgram({{GL_VERTEX_SHADER, "sim/force.vert"}}, floor,
                                                        {"outPosition", "outVelocity"});
  EXPECT_EQ(without.uniform("floorY"), -1);
  EXPECT_NE(with.uniform("floorY"), -1);
}
