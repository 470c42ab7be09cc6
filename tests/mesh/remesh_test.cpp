// Re-tetrahedralisation from a mesh's own boundary (src/mesh/remesh.cpp).
#include "remesh.h"

#include "boundary.h"
#include "generate_beam.h"
#include "generate_liver.h"
#include "mesh_stats.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <map>

using namespace mfem;

TEST(Remesh, RefinesToAboutTheTargetAndKeepsTheBodyAndItsSurfaceVertices) {
  const mesh::TetMesh liver = mesh::generateLiver();
  for (const std::size_t target : {2 * liver.position.size(), 4 * liver.position.size()}) {
    const mesh::TetMesh fine = mesh::remesh(liver, target, "liver");
    // Within 10 % of the target (remesh's own acceptance), and never below the surface's vertices.
    EXPECT_NEAR(double(fine.position.size()), double(target), 0.1 * double(target) + 1.0);
    EXPECT_EQ(fine.report.flippedTets, 0u);
    EXPECT_EQ(fine.report.connectedParts, 1u);
    // The same body: TetGen fills the same closed surface (Steiner points lie on its faces).
    constexpr double kVolume = 1e-6;  // relative: TetGen's unit frame rounds the Steiner points (~1e-7 seen)
    EXPECT_NEAR(mesh::meshVolume(fine), mesh::meshVolume(liver), kVolume * mesh::meshVolume(liver));
    // Every surface vertex of the input is a vertex of the output, at the same place.
    const mesh::Box b = mesh::boundingBox(liver.position);
    const std::vector<std::uint32_t> match = mesh::matchVertices(liver.position, fine.position, 1e-9 * glm::length(b.max - b.min));
    for (const glm::uvec3& f : mesh::boundaryFaces(liver))
      for (int k = 0; k < 3; ++k) EXPECT_NE(match[f[k]], mesh::kNoVertex) << "surface vertex " << f[k];
  }
}

TEST(MatchVertices, FindsTheVertexAtTheSamePlaceAndNothingElse) {
  const std::vector<glm::dvec3> to{{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {1e-12, 1, 0}};
  const std::vector<glm::dvec3> from{{1, 0, 0}, {0.5, 0.5, 0}, {0, 0, 1e-13}, {0, 1, 0}};
  const std::vector<std::uint32_t> m = mesh::matchVertices(from, to, 1e-9);
  ASSERT_EQ(m.size(), from.size());
  EXPECT_EQ(m[0], 1u);
  EXPECT_EQ(m[1], mesh::kNoVertex);
  EXPECT_EQ(m[2], 0u);
  EXPECT_EQ(m[3], 2u);  // the nearer of two candidates within the tolerance
}

namespace {

// Twice the signed volume times 3 the closed surface encloses (divergence theorem), and its area.
double enclosedVolume(const mesh::SurfaceMesh& s) {
  double v = 0.0;
  for (const glm::uvec3& t : s.triangles)
    v += glm::dot(s.position[t[0]], glm::cross(s.position[t[1]], s.position[t[2]])) / 6.0;
  return v;
}
double area(const mesh::SurfaceMesh& s) {
  double a = 0.0;
  for (const glm::uvec3& t : s.triangles)
    a += 0.5 * glm::length(glm::cross(s.position[t[1]] - s.position[t[0]], s.position[t[2]] - s.position[t[0]]));
  return a;
}

}  // namespace

TEST(SubdivideSurface, SplitsEveryLongEdgeAndKeepsTheSurfaceItself) {
  const mesh::TetMesh liver = mesh::generateLiver();
  const mesh::SurfaceMesh surface{liver.position, mesh::boundaryFaces(liver)};
  double longest = 0.0;
  for (const glm::uvec3& t : surface.triangles)
    for (int k = 0; k < 3; ++k) longest = std::max(longest, glm::length(surface.position[t[k]] - surface.position[t[(k + 1) % 3]]));
  const double maxEdge = 0.3 * longest;
  const mesh::SurfaceMesh fine = mesh::subdivideSurface(surface, maxEdge);
  EXPECT_GT(fine.triangles.size(), 2 * surface.triangles.size());
  // No edge above the bound; every edge still has exactly two triangles, in opposite directions
  // (closed and consistently oriented, so TetGen can fill it).
  std::map<std::pair<std::uint32_t, std::uint32_t>, int> directed;
  for (const glm::uvec3& t : fine.triangles)
    for (int k = 0; k < 3; ++k) {
      const std::uint32_t a = t[k], b = t[(k + 1) % 3];
      EXPECT_LE(glm::length(fine.position[a] - fine.position[b]), maxEdge * (1.0 + 1e-12));
      ++directed[{a, b}];
    }
  for (const auto& [e, count] : directed) {
    EXPECT_EQ(count, 1) << "edge " << e.first << "-" << e.second << " twice in one direction";
    EXPECT_EQ(directed.count({e.second, e.first}), 1u) << "edge " << e.first << "-" << e.second << " open";
  }
  // The same surface: the old vertices where they were, area and enclosed volume unchanged.
  for (std::size_t v = 0; v < surface.position.size(); ++v) EXPECT_EQ(fine.position[v], surface.position[v]);
  EXPECT_NEAR(area(fine), area(surface), 1e-12 * area(surface));
  EXPECT_NEAR(enclosedVolume(fine), enclosedVolume(surface), 1e-12 * std::abs(enclosedVolume(surface)));
  // A bound above every edge changes nothing.
  EXPECT_EQ(mesh::subdivideSurface(surface, 2.0 * longest).triangles.size(), surface.triangles.size());
}

TEST(Remesh, MatchedSurfaceSamplesTheSurfaceAsDenselyAsTheInside) {
  const mesh::TetMesh liver = mesh::generateLiver();
  const std::size_t target = 4 * liver.position.size();
  const mesh::TetMesh kept = mesh::remesh(liver, target, "liver", /*keepSurface=*/true);
  const mesh::TetMesh matched = mesh::remesh(liver, target, "liver", /*keepSurface=*/true, /*matchSurface=*/true);
  EXPECT_NEAR(double(matched.position.size()), double(target), 0.1 * double(target) + 1.0);
  EXPECT_EQ(matched.report.flippedTets, 0u);
  EXPECT_NEAR(mesh::meshVolume(matched), mesh::meshVolume(liver), 1e-6 * mesh::meshVolume(liver));
  // The kept surface has the input's boundary vertices alone; the matched one more of them.
  const auto surfaceCount = [](const mesh::TetMesh& m) {
    const std::vector<std::uint8_t> on = mesh::boundaryVertices(mesh::boundaryFaces(m), m.position.size());
    return std::size_t(std::count(on.begin(), on.end(), 1));
  };
  const std::size_t input = surfaceCount(liver);
  EXPECT_EQ(surfaceCount(kept), input);
  EXPECT_GT(surfaceCount(matched), input * 3 / 2);
  // Surface edges no longer than the inside's: the mean boundary edge within 1.5x the mean edge.
  double boundaryEdges = 0.0;
  std::size_t count = 0;
  for (const glm::uvec3& f : mesh::boundaryFaces(matched))
    for (int k = 0; k < 3; ++k, ++count) boundaryEdges += glm::length(matched.position[f[k]] - matched.position[f[(k + 1) % 3]]);
  double tetEdges = 0.0;
  for (const auto& tet : matched.tets)
    for (int a = 0; a < 4; ++a)
      for (int c = a + 1; c < 4; ++c) tetEdges += glm::length(matched.position[tet[a]] - matched.position[tet[c]]);
  const double meanTetEdge = tetEdges / (6.0 * double(matched.tets.size()));
  EXPECT_LT(boundaryEdges / double(count), 1.5 * meanTetEdge);
  // Still every input surface vertex, at the same place.
  const mesh::Box b = mesh::boundingBox(liver.position);
  const std::vector<std::uint32_t> match = mesh::matchVertices(liver.position, matched.position, 1e-9 * glm::length(b.max - b.min));
  for (const glm::uvec3& f : mesh::boundaryFaces(liver))
    for (int k = 0; k < 3; ++k) EXPECT_NE(match[f[k]], mesh::kNoVertex) << "surface vertex " << f[k];
}

TEST(Remesh, KeepsABodysCavityEmpty) {
  // A 6 x 6 x 6 block of cubes with the tets of its central 2 x 2 x 2 cubes removed: a closed void,
  // whose walls are part of the boundary TetGen is given. TetGen fills the void; remesh must not.
  const mesh::TetMesh block = mesh::generateBeam(7, 7, 7, 6.0, 6.0, 6.0);
  mesh::TetMesh hollow;
  hollow.position = block.position;
  for (const glm::uvec4& t : block.tets) {
    glm::dvec3 c(0.0);
    for (int a = 0; a < 4; ++a) c += 0.25 * block.position[t[a]];
    const bool inVoid = c.x > 2.0 && c.x < 4.0 && c.y > 2.0 && c.y < 4.0 && c.z > 2.0 && c.z < 4.0;
    if (!inVoid) hollow.tets.push_back(t);
  }
  const double volume = mesh::meshVolume(hollow);
  ASSERT_NEAR(volume, 216.0 - 8.0, 1e-9);
  for (const bool keepSurface : {false, true}) {
    const mesh::TetMesh fine = mesh::remesh(hollow, 3 * hollow.position.size(), "hollow", keepSurface, keepSurface);
    EXPECT_NEAR(mesh::meshVolume(fine), volume, 1e-6 * volume) << "keepSurface " << keepSurface;
    // No vertex strictly inside the void: the points only the void's tets used went with them.
    for (const glm::dvec3& p : fine.position) {
      const bool inVoid = p.x > 2.0 + 1e-9 && p.x < 4.0 - 1e-9 && p.y > 2.0 + 1e-9 && p.y < 4.0 - 1e-9 && p.z > 2.0 + 1e-9 && p.z < 4.0 - 1e-9;
      EXPECT_FALSE(inVoid) << p.x << " " << p.y << " " << p.z;
    }
    EXPECT_EQ(fine.report.connectedParts, 1u);
  }
}
