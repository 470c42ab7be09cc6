#include "generate_beam.h"

#include "mesh_stats.h"

#include <gtest/gtest.h>

using namespace mfem;

TEST(GenerateBeam, PaperBeamCountsAndVolume) {
  const mesh::TetMesh m = mesh::generateBeam(4, 4, 11, 0.3, 0.3, 1.0);
  EXPECT_EQ(m.position.size(), 176u);
  EXPECT_EQ(m.tets.size(), 450u);
  constexpr double kTol = 1e-12;  // sum of 450 exact-ish small volumes
  EXPECT_NEAR(mesh::meshVolume(m), 0.3 * 0.3 * 1.0, kTol);
  EXPECT_EQ(m.report.flippedTets, 0u);  // generated positively oriented
  EXPECT_EQ(m.report.connectedParts, 1u);
}

TEST(GenerateBeam, FacesMatchBetweenCubes) {
  // Conforming: only the outer faces are unshared, 2 triangles per boundary square.
  const mesh::TetMesh m = mesh::generateBeam(4, 4, 11, 0.3, 0.3, 1.0);
  EXPECT_EQ(mesh::boundaryFaceCount(m), 2u * 2u * (3 * 3 + 3 * 10 + 3 * 10));
}

TEST(GenerateBeam, LatticeSpansTheBox) {
  const mesh::TetMesh m = mesh::generateBeam(3, 5, 2, 2.0, 4.0, 0.5);
  const mesh::Box b = mesh::boundingBox(m.position);
  EXPECT_EQ(b.min, glm::dvec3(0.0));
  EXPECT_EQ(b.max, glm::dvec3(2.0, 4.0, 0.5));
  EXPECT_EQ(m.position[1], glm::dvec3(1.0, 0.0, 0.0));  // index i + nx (j + ny k)
  EXPECT_EQ(m.position[3], glm::dvec3(0.0, 1.0, 0.0));
}

TEST(GenerateBeam, BadArgumentsThrow) {
  EXPECT_THROW(mesh::generateBeam(1, 4, 4, 1, 1, 1), mesh::MeshError);
  EXPECT_THROW(mesh::generateBeam(4, 4, 4, 0, 1, 1), mesh::MeshError);
  EXPECT_THROW(mesh::generateBeam(4, 4, 4, 1, -1, 1), mesh::MeshError);
  EXPECT_THROW(mesh::generateBeam(100000, 100000, 4, 1, 1, 1), mesh::MeshError);
}
