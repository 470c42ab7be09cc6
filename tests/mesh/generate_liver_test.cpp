#include "generate_liver.h"

#include "mesh_stats.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <map>

using namespace mfem;

namespace {
double signedVolume(const mesh::SurfaceMesh& s) {
  double v = 0.0;
  for (const auto& t : s.triangles)
    v += glm::dot(s.position[t[0]], glm::cross(s.position[t[1]], s.position[t[2]])) / 6.0;
  return v;
}
}  // namespace

TEST(GenerateLiver, SurfaceIsClosedAndOutward) {
  const mesh::SurfaceMesh s = mesh::liverSurface(3);
  std::map<std::pair<unsigned, unsigned>, int> directed;
  for (const auto& t : s.triangles)
    for (int k = 0; k < 3; ++k) ++directed[{t[k], t[(k + 1) % 3]}];
  for (const auto& [e, n] : directed) {
    EXPECT_EQ(n, 1);
    EXPECT_EQ(directed.count({e.second, e.first}), 1u);  // every edge has its twin: closed, consistent
  }
  EXPECT_GT(signedVolume(s), 0.0);
  for (const auto& p : s.position) {
    constexpr double kIsoTol = 1e-6;  // bisection converges to ~1e-16 m; field slope is O(100)/m
    EXPECT_NEAR(mesh::liverField(p), 1.0, kIsoTol);
  }
}

TEST(GenerateLiver, CountsLikeTheSeedLiver) {
  const mesh::TetMesh m = mesh::generateLiver();
  EXPECT_GE(m.position.size(), 1000u);
  EXPECT_LE(m.position.size(), 1400u);
  EXPECT_GE(m.tets.size(), 3400u);
  EXPECT_LE(m.tets.size(), 4400u);
  EXPECT_EQ(m.report.connectedParts, 1u);
  const mesh::Box b = mesh::boundingBox(m.position);
  constexpr double kWidthTol = 0.02;  // "about 0.25 m wide"
  EXPECT_NEAR(b.max.x - b.min.x, 0.25, kWidthTol);
  // The tet volume equals the surface's enclosed volume (TetGen fills it exactly).
  constexpr double kVolumeRelTol = 1e-6;  // TetGen places boundary Steiner points in its own (unit-box) arithmetic
  const double surfaceVolume = signedVolume(mesh::liverSurface(3));
  EXPECT_NEAR(mesh::meshVolume(m), surfaceVolume, kVolumeRelTol * surfaceVolume);
}

TEST(GenerateLiver, ScalarIsNormalisedDistance) {
  const mesh::TetMesh m = mesh::generateLiver();
  ASSERT_EQ(m.scalar.size(), m.position.size());
  EXPECT_EQ(*std::max_element(m.scalar.begin(), m.scalar.end()), 1.0);
  EXPECT_GE(*std::min_element(m.scalar.begin(), m.scalar.end()), 0.0);
  const std::size_t onSurface = static_cast<std::size_t>(std::count_if(m.scalar.begin(), m.scalar.end(), [](double s) {
    constexpr double kOnSurface = 1e-9;  // boundary points lie on the input triangles
    return s < kOnSurface;
  }));
  EXPECT_GE(onSurface, 642u);  // at least the icosphere's points
}

TEST(GenerateLiver, IsDeterministic) {
  const mesh::TetMesh a = mesh::generateLiver(), b = mesh::generateLiver();
  EXPECT_EQ(a.position, b.position);
  EXPECT_EQ(a.tets, b.tets);
}
