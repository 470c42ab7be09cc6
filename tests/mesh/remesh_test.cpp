// Re-tetrahedralisation from a mesh's own boundary (src/mesh/remesh.cpp).
#include "remesh.h"

#include "boundary.h"
#include "generate_liver.h"
#include "mesh_stats.h"

#include <gtest/gtest.h>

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
