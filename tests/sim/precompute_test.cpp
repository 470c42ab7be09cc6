#include "sim/core/precompute.h"

#include "sim/core/point_response.h"
#include "lattice.h"

#include <gtest/gtest.h>

#include <cmath>
#include <numeric>

using namespace mfem::sim;
using namespace mfem::sim::core;

namespace {

// The solvers' MLS gradient (point_response.h).
Mat3 gradientAt(const PointData& d, const std::vector<Vec3>& x, std::uint32_t i) { return deformationGradient(d, x, i); }

}  // namespace

TEST(Precompute, BeamHasPaperCountsAndExactTotals) {
  const auto mesh = mfem::test::beamMesh();
  ASSERT_EQ(mesh.position.size(), 176u);
  ASSERT_EQ(mesh.tets.size(), 450u);
  const PointData d = initPointData(mesh, Kernel::Normal, 2.0, 1000.0);
  constexpr Real kSum = 1e-12;  // 176 positive terms in double
  EXPECT_NEAR(std::accumulate(d.volume.begin(), d.volume.end(), 0.0), 0.3 * 0.3 * 1.0, kSum);
  EXPECT_NEAR(std::accumulate(d.mass.begin(), d.mass.end(), 0.0), 90.0, kSum * 1000);
  EXPECT_NEAR(d.minSpacing, 0.1, kSum);
  EXPECT_NEAR(d.restDiagonal, std::sqrt(0.3 * 0.3 + 0.3 * 0.3 + 1.0), kSum);
  EXPECT_EQ(d.isolated, 0u);
}

TEST(Precompute, GradientPatchTestForEveryKernel) {
  const auto mesh = mfem::test::beamMesh();
  const Mat3 B(Vec3(1.2, 0.1, -0.3), Vec3(0.2, 0.8, 0.05), Vec3(-0.1, 0.4, 1.5));
  const Vec3 c(0.3, -2.0, 1.0);
  for (Kernel k : {Kernel::Normal, Kernel::Spiky, Kernel::Blobby}) {
    const PointData d = initPointData(mesh, k, 2.0);
    std::vector<Vec3> x(d.size());
    for (std::size_t i = 0; i < d.size(); ++i) x[i] = B * d.restPosition[i] + c;
    constexpr Real kRoundOff = 1e-11;  // sum of ~80 terms of size |B| * |A^-1 x w| ~ 1e1 in double
    for (std::uint32_t i = 0; i < d.size(); ++i) {
      const Mat3 F = gradientAt(d, x, i);
      for (int col = 0; col < 3; ++col)
        for (int r = 0; r < 3; ++r) ASSERT_NEAR(F[col][r], B[col][r], kRoundOff) << "point " << i;
    }
  }
}

TEST(Precompute, ReverseListsHoldForwardVectors) {
  const PointData d = initPointData(mfem::test::latticeMesh({3, 4, 5}, {0.2, 0.3, 0.5}), Kernel::Spiky, 1.7);
  ASSERT_EQ(d.reverseNeighbours.size(), d.neighbours.size());
  for (std::uint32_t p = 0; p < d.size(); ++p)
    for (std::uint32_t e = d.reverseOffset[p]; e < d.reverseOffset[p + 1]; ++e) {
      const std::uint32_t k = d.reverseNeighbours[e];
      const auto first = d.neighbours.begin() + d.neighbourOffset[k], last = d.neighbours.begin() + d.neighbourOffset[k + 1];
      const auto it = std::lower_bound(first, last, p);
      ASSERT_TRUE(it != last && *it == p) << p << " listed as neighbour of " << k;
      EXPECT_EQ(d.dkp[e], d.dij[std::size_t(it - d.neighbours.begin())]);  // d_kp, never d_pk
    }
}

TEST(Precompute, NeighboursAreExactlyThePointsInsideSupport) {
  const PointData d = initPointData(mfem::test::latticeMesh({5, 4, 6}, {0.4, 0.3, 0.5}), Kernel::Normal, 1.5);
  for (std::uint32_t i = 0; i < d.size(); ++i) {
    std::vector<std::uint32_t> brute;
    for (std::uint32_t j = 0; j < d.size(); ++j)
      if (j != i && glm::length(d.restPosition[j] - d.restPosition[i]) < d.support[i]) brute.push_back(j);
    const std::vector<std::uint32_t> grid(d.neighbours.begin() + d.neighbourOffset[i],
                                          d.neighbours.begin() + d.neighbourOffset[i + 1]);
    EXPECT_EQ(grid, brute) << "point " << i;
  }
}

TEST(Precompute, SmallSupportGrowsForConditioning) {
  // h = 0.6 mean edges (= 0.75 lattice spacings) reaches no neighbour at all: every point must grow.
  const PointData d = initPointData(mfem::test::latticeMesh({3, 3, 3}, {0.2, 0.2, 0.2}), Kernel::Normal, 0.6);
  EXPECT_EQ(d.grownSupport, d.size());
  EXPECT_EQ(d.isolated, 0u);
  for (std::uint32_t i = 0; i < d.size(); ++i) EXPECT_GT(d.support[i], d.baseSupport);
  const PointData wide = initPointData(mfem::test::latticeMesh({3, 3, 3}, {0.2, 0.2, 0.2}), Kernel::Normal, 2.0);
  EXPECT_EQ(wide.grownSupport, 0u);
}

TEST(Precompute, KernelDensityVolumesApproximateLattice) {
  const auto mesh = mfem::test::latticeMesh({7, 7, 7}, {0.6, 0.6, 0.6});
  const PointData d = initPointData(mesh, Kernel::Normal, 2.0, 1000.0, Integration::Nodal, VolumeSource::KernelDensity);
  const std::uint32_t centre = (3 * 7 + 3) * 7 + 3, corner = 0;
  // The estimate is scaled so the mean density is rho; interior points then sit near the cell
  // volume (0.1 m)^3 and boundary points (half the neighbours) get larger volumes.
  constexpr Real kInterior = 0.5;  // kernel estimate vs lattice cell volume, loose by nature
  EXPECT_NEAR(d.volume[centre] / 1e-3, 1.0, kInterior);
  EXPECT_GT(d.volume[corner], d.volume[centre]);
}

TEST(Precompute, BadInputThrows) {
  mfem::mesh::TetMesh empty;
  EXPECT_THROW(initPointData(empty, Kernel::Normal, 2.0), std::invalid_argument);
  auto mesh = mfem::test::latticeMesh({2, 2, 2}, {1, 1, 1});
  EXPECT_THROW(initPointData(mesh, Kernel::Normal, 0.0), std::invalid_argument);
  EXPECT_THROW(initPointData(mesh, Kernel::Normal, 2.0, -1.0), std::invalid_argument);
  mesh.tets[0][2] = 99;
  EXPECT_THROW(initPointData(mesh, Kernel::Normal, 2.0), std::invalid_argument);
}
