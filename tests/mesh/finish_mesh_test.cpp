// The shared validation/fix pass, exercised through hand-made .tet files (finishMesh runs for every format).
#include "load_mesh.h"
#include "mesh_stats.h"
#include "temp_files.h"

#include <gmock/gmock.h>

using ::testing::HasSubstr;
using namespace mfem;

TEST(FinishMesh, CubeLoadsWithVolumeOne) {
  test::TempDir d;
  const mesh::TetMesh m = mesh::loadMesh(d.write("cube.tet", test::cubeTet()));
  EXPECT_EQ(m.position.size(), 8u);
  EXPECT_EQ(m.tets.size(), 5u);
  EXPECT_TRUE(m.scalar.empty());
  constexpr double kTol = 1e-12;  // exact coordinates: only rounding of a few products
  EXPECT_NEAR(mesh::meshVolume(m), 1.0, kTol);
  EXPECT_EQ(m.report.flippedTets, 0u);
  EXPECT_EQ(m.report.droppedVertices, 0u);
  EXPECT_EQ(m.report.connectedParts, 1u);
}

TEST(FinishMesh, NegativeTetsAreFlippedAndCounted) {
  test::TempDir d;
  std::string s = test::cubeTet();
  s.replace(s.find("1 2 4 7"), 7, "2 1 4 7");  // central tet now negative
  s.replace(s.find("0 1 2 4"), 7, "0 2 1 4");
  const mesh::TetMesh m = mesh::loadMesh(d.write("flip.tet", s));
  EXPECT_EQ(m.report.flippedTets, 2u);
  for (const auto& t : m.tets) EXPECT_GT(mesh::tetDeterminant(m, t), 0.0);
  constexpr double kTol = 1e-12;  // exact coordinates
  EXPECT_NEAR(mesh::meshVolume(m), 1.0, kTol);
}

TEST(FinishMesh, UnreferencedVerticesAreDroppedWithTheirScalar) {
  test::TempDir d;
  const std::string s = "tet 6 1\n9 9 9 100\n0 0 0 0\n1 0 0 1\n8 8 8 200\n0 1 0 2\n0 0 1 3\n1 2 4 5\n";
  const mesh::TetMesh m = mesh::loadMesh(d.write("unused.tet", s));
  EXPECT_EQ(m.report.droppedVertices, 2u);
  ASSERT_EQ(m.position.size(), 4u);
  ASSERT_EQ(m.scalar.size(), 4u);
  EXPECT_EQ(m.scalar, (std::vector<double>{0, 1, 2, 3}));
  EXPECT_EQ(m.tets[0], glm::uvec4(0, 1, 2, 3));
  EXPECT_EQ(m.position[0], glm::dvec3(0.0));
}

TEST(FinishMesh, DisconnectedPartsAreCounted) {
  test::TempDir d;
  const std::string s = "tet 8 2\n0 0 0\n1 0 0\n0 1 0\n0 0 1\n5 0 0\n6 0 0\n5 1 0\n5 0 1\n0 1 2 3\n4 5 6 7\n";
  EXPECT_EQ(mesh::loadMesh(d.write("two.tet", s)).report.connectedParts, 2u);
}

TEST(FinishMesh, IndexOutOfRangeNamesFileLineAndTet) {
  test::TempDir d;
  const std::string s = "tet 4 2\n# corners\n0 0 0\n1 0 0\n0 1 0\n0 0 1\n0 1 2 3\n0 1 2 4\n";
  EXPECT_THAT(test::loadError(d.write("liver.tet", s)),
              HasSubstr("liver.tet:8: tetrahedron 1 uses vertex 4 but the file has 4 vertices (0-based)"));
}

TEST(FinishMesh, NegativeIndexIsOutOfRange) {
  test::TempDir d;
  const std::string s = "tet 4 1\n0 0 0\n1 0 0\n0 1 0\n0 0 1\n0 1 -2 3\n";
  EXPECT_THAT(test::loadError(d.write("neg.tet", s)), HasSubstr("neg.tet:6: tetrahedron 0 uses vertex -2"));
}

TEST(FinishMesh, ZeroVolumeTetIsAnError) {
  test::TempDir d;
  const std::string s = "tet 5 2\n0 0 0\n1 0 0\n0 1 0\n0 0 1\n1 1 0\n0 1 2 3\n0 1 2 4\n";
  EXPECT_THAT(test::loadError(d.write("flat.tet", s)), HasSubstr("flat.tet:8: tetrahedron 1 is degenerate"));
}

TEST(FinishMesh, RepeatedVertexInTetIsDegenerate) {
  test::TempDir d;
  const std::string s = "tet 4 1\n0 0 0\n1 0 0\n0 1 0\n0 0 1\n0 1 1 3\n";
  EXPECT_THAT(test::loadError(d.write("rep.tet", s)), HasSubstr("rep.tet:6: tetrahedron 0 is degenerate"));
}

TEST(FinishMesh, DegeneracyIsRelativeToMeshScale) {
  test::TempDir d;
  // A 1 micrometre cube: absolute volumes of 1e-18 are fine when the whole mesh is that small.
  std::string s = "tet 8 5\n";
  for (int c = 0; c < 8; ++c)
    s += std::to_string((c & 1) * 1e-6) + " " + std::to_string(((c >> 1) & 1) * 1e-6) + " " + std::to_string(((c >> 2) & 1) * 1e-6) + "\n";
  s += "1 2 4 7\n0 1 2 4\n3 1 7 2\n5 1 4 7\n6 2 7 4\n";
  EXPECT_EQ(mesh::loadMesh(d.write("tiny.tet", s)).tets.size(), 5u);
}

TEST(FinishMesh, NoTetrahedraIsAnError) {
  test::TempDir d;
  EXPECT_THAT(test::loadError(d.write("empty.tet", "tet 1 0\n0 0 0\n")), HasSubstr("no tetrahedra"));
}
