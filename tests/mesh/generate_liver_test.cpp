#include "generate_liver.h"

#include "mesh_stats.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <map>
#include <vector>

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

TEST(GenerateLiver, CountsLikeThePaperLiver) {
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

// What makes it read as a liver: the right lobe is a tall wedge, the left lobe thin, the inferior
// face flat. Heights are the y extent of the surface in a 2 cm slab of x.
TEST(GenerateLiver, HasAWedgeRightLobeAThinLeftLobeAndAFlatInferiorFace) {
  const mesh::SurfaceMesh s = mesh::liverSurface(3);
  const mesh::Box b = mesh::boundingBox(s.position);
  auto heightNear = [&](double x) {
    double lo = 1e9, hi = -1e9;
    for (const auto& p : s.position)
      if (std::abs(p.x - x) < 0.01) lo = std::min(lo, p.y), hi = std::max(hi, p.y);
    return hi - lo;
  };
  const double right = heightNear(b.max.x - 0.06), left = heightNear(b.min.x + 0.02);
  EXPECT_GT(right, 0.12);        // m: the right lobe stands ~15 cm
  EXPECT_LT(left, 0.3 * right);  // the left lobe thins to an edge
  // Inferior face: of the surface facing down (normal within 60 degrees of -y), most of the area
  // faces one way (within 12 degrees of its mean normal): 65 % measured, a sphere's underside ~5 %.
  glm::dvec3 meanDown(0.0);
  std::vector<std::pair<glm::dvec3, double>> down;  // unit normal, area
  for (const auto& t : s.triangles) {
    const glm::dvec3 n = glm::cross(s.position[t[1]] - s.position[t[0]], s.position[t[2]] - s.position[t[0]]);
    const double area = 0.5 * glm::length(n);
    if (area == 0.0 || n.y / (2.0 * area) > -0.5) continue;
    down.emplace_back(n / (2.0 * area), area);
    meanDown += n;
  }
  meanDown = glm::normalize(meanDown);
  double total = 0.0, flat = 0.0;
  for (const auto& [n, area] : down) {
    total += area;
    if (glm::dot(n, meanDown) > std::cos(glm::radians(12.0))) flat += area;
  }
  EXPECT_GT(flat, 0.5 * total);
  EXPECT_LT(meanDown.x, -0.2);  // a face rising towards the left lobe (-x) has its normal tilted to -x
}
