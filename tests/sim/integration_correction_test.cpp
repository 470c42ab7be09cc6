// The integration correction (src/sim/core/integration_correction.h): the corrected MLS vectors
// integrate every constant gradient exactly (sum_i V_i d_ip = the boundary's area vector at p),
// stay exact for affine motions, and so a uniformly stressed irregular body feels forces only on
// its surface, equal to the traction P b_p.
#include "sim/core/integration_correction.h"

#include "mesh/load_mesh.h"
#include "sim/core/elasticity.h"
#include "sim/core/point_response.h"
#include "sim/cpu/cpu_solver.h"
#include "sim/scene.h"
#include "lattice.h"

#include <gtest/gtest.h>

#include <filesystem>

using namespace mfem::sim;
using namespace mfem::sim::core;

namespace {

mfem::mesh::TetMesh shippedLiver() {
  return mfem::mesh::loadMesh(loadScene(std::filesystem::path(MFEM_DATA_DIR) / "scenes" / "liver.json").mesh);
}

double maxLength(const std::vector<Vec3>& v) {
  double m = 0.0;
  for (const Vec3& x : v) m = std::max(m, glm::length(x));
  return m;
}

}  // namespace

TEST(IntegrationCorrection, CorrectedVectorsIntegrateConstantGradientsExactly) {
  const auto mesh = shippedLiver();
  for (Kernel k : {Kernel::Normal, Kernel::Spiky, Kernel::Blobby}) {
    const PointData d = initPointData(mesh, k, 2.0, 1000.0, Integration::Consistent);
    RecordProperty("residualBefore" + std::to_string(int(k)), std::to_string(d.integration.residualBefore));
    RecordProperty("iterations" + std::to_string(int(k)), d.integration.iterations);
    // The MLS vectors alone miss the divergence theorem by a sizeable fraction of a surface
    // point's area vector (the liver's irregular TetGen points); the corrected ones by rounding.
    EXPECT_GT(d.integration.residualBefore, 0.05) << int(k);
    EXPECT_LT(d.integration.residualAfter, 1e-8) << int(k);
    const std::vector<Vec3> b = boundaryAreaVectors(mesh), g = integratedGradients(d);
    double worst = 0.0;
    for (std::size_t p = 0; p < d.size(); ++p) worst = std::max(worst, glm::length(g[p] - b[p]));
    EXPECT_LT(worst, 1e-8 * maxLength(b)) << int(k);
  }
}

TEST(IntegrationCorrection, AffineMotionsStayExact) {
  const auto mesh = shippedLiver();
  const PointData d = initPointData(mesh, Kernel::Normal, 2.0, 1000.0, Integration::Consistent);
  const Mat3 B(Vec3(1.2, 0.1, -0.3), Vec3(0.2, 0.8, 0.05), Vec3(-0.1, 0.4, 1.5));
  std::vector<Vec3> x(d.size());
  for (std::size_t i = 0; i < x.size(); ++i) x[i] = B * d.restPosition[i] + Vec3(0.3, -2.0, 1.0);
  for (std::uint32_t i = 0; i < d.size(); ++i) {
    const Mat3 F = deformationGradient(d, x, i);
    for (int c = 0; c < 3; ++c) ASSERT_LT(glm::length(F[c] - B[c]), 1e-9) << i;  // 1.5 m offsets, ~50 terms
  }
}

TEST(IntegrationCorrection, UniformStressLoadsOnlyTheSurfaceWithItsTraction) {
  // x = A X (a 5 % stretch with shear): every F is A, every first Piola-Kirchhoff stress P the
  // same, and f_p = -P sum_i V_i d_ip = -P b_p exactly: 0 inside, the traction on the surface.
  const auto mesh = shippedLiver();
  Settings s;
  s.material.E = 3e4;
  s.material.nu = 0.45;
  s.material.stabilization = 0.0;
  s.gravity = Vec3(0.0);
  s.fixed.clear();
  s.integration = Integration::Consistent;
  cpu::CpuSolver solver(mesh, s, 1);
  const PointData& d = solver.pointData();
  const Mat3 A(Vec3(1.05, 0.02, 0.0), Vec3(0.01, 0.97, 0.03), Vec3(0.0, -0.02, 1.02));
  std::vector<Vec3> x(d.size());
  for (std::size_t i = 0; i < x.size(); ++i) x[i] = A * d.restPosition[i];
  solver.setState(x, std::vector<Vec3>(x.size(), Vec3(0.0)));
  const PointResponse r = pointResponse(d, x, 0, solver.settings().material);
  const Mat3 P = -r.forceMatrix / d.volume[0];  // G_i = -V_i P_i
  const std::vector<Vec3> b = boundaryAreaVectors(mesh);
  const auto f = solver.internalForces();
  double worst = 0.0, traction = 0.0;
  for (std::size_t p = 0; p < d.size(); ++p) {
    worst = std::max(worst, glm::length(f[p] - (-P * b[p])));
    traction = std::max(traction, glm::length(P * b[p]));
  }
  ASSERT_GT(traction, 0.0);
  EXPECT_LT(worst, 1e-7 * traction) << "worst " << worst << " N against a largest traction of " << traction << " N";
}

TEST(IntegrationCorrection, NodalIsThePapersVectorsUntouched) {
  const auto mesh = mfem::test::beamMesh();
  const PointData nodal = initPointData(mesh, Kernel::Normal, 2.0, 1000.0);
  const PointData consistent = initPointData(mesh, Kernel::Normal, 2.0, 1000.0, Integration::Consistent);
  EXPECT_EQ(nodal.integration.iterations, 0);
  ASSERT_EQ(nodal.dij.size(), consistent.dij.size());
  double change = 0.0, largest = 0.0;
  for (std::size_t e = 0; e < nodal.dij.size(); ++e) {
    // The paper's d_ij = A_i^-1 x_ij w_ij, recomputed here.
    change = std::max(change, glm::length(consistent.dij[e] - nodal.dij[e]));
    largest = std::max(largest, glm::length(nodal.dij[e]));
  }
  EXPECT_GT(change, 1e-3 * largest);  // the beam's surface points are one-sided: the correction acts
  for (std::uint32_t i = 0; i < nodal.size(); ++i)
    for (std::uint32_t e = nodal.neighbourOffset[i]; e < nodal.neighbourOffset[i + 1]; ++e) {
      const Vec3 xij = nodal.restPosition[nodal.neighbours[e]] - nodal.restPosition[i];
      const Vec3 paper = nodal.momentInverse[i] * xij * kernelWeight(Kernel::Normal, glm::length(xij), nodal.support[i]);
      ASSERT_LT(glm::length(nodal.dij[e] - paper), 1e-12 * largest) << i;
    }
  EXPECT_THROW(initPointData(mesh, Kernel::Normal, 2.0, 1000.0, Integration::Consistent, VolumeSource::KernelDensity),
               std::invalid_argument);
}
