#include "load_mesh.h"

#include "binary_bytes.h"
#include "temp_files.h"

#include <gmock/gmock.h>

using ::testing::HasSubstr;
using namespace mfem;

namespace {
const char* kCorners[4] = {"0 0 0", "1 0 0", "0 1 0", "0 0 1"};
}

TEST(ReadGmsh, Version1SparseIdsAndMixedElements) {
  test::TempDir d;
  std::string s = "$NOD\n4\n";
  for (int i = 0; i < 4; ++i) s += std::to_string(10 * (i + 1)) + " " + kCorners[i] + "\n";
  s += "$ENDNOD\n$ELM\n2\n1 2 1 1 3 10 20 30\n2 4 1 1 4 10 20 30 40\n$ENDELM\n";
  const mesh::TetMesh m = mesh::loadMesh(d.write("v1.msh", s));
  EXPECT_EQ(m.tets.size(), 1u);
  EXPECT_EQ(m.report.skippedElements, 1u);
  EXPECT_EQ(m.tets[0], glm::uvec4(0, 1, 2, 3));
}

TEST(ReadGmsh, Version22AsciiWithQuadraticTet) {
  test::TempDir d;
  std::string s = "$MeshFormat\n2.2 0 8\n$EndMeshFormat\n$PhysicalNames\n1\n3 1 \"body\"\n$EndPhysicalNames\n$Nodes\n10\n";
  const char* mids[6] = {"0.5 0 0", "0.5 0.5 0", "0 0.5 0", "0 0 0.5", "0.5 0 0.5", "0 0.5 0.5"};
  for (int i = 0; i < 10; ++i) s += std::to_string(i + 1) + " " + (i < 4 ? kCorners[i] : mids[i - 4]) + "\n";
  s += "$EndNodes\n$Elements\n1\n1 11 2 0 1 1 2 3 4 5 6 7 8 9 10\n$EndElements\n";
  const mesh::TetMesh m = mesh::loadMesh(d.write("q.msh", s));
  EXPECT_EQ(m.tets.size(), 1u);
  EXPECT_EQ(m.report.reducedQuadraticTets, 1u);
  EXPECT_EQ(m.report.droppedVertices, 6u);
}

TEST(ReadGmsh, Version22Binary) {
  test::TempDir d;
  std::string s = "$MeshFormat\n2.2 1 8\n";
  test::put<std::int32_t>(s, 1, false);
  s += "\n$EndMeshFormat\n$Nodes\n4\n";
  const double xyz[4][3] = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {0, 0, 1}};
  for (int i = 0; i < 4; ++i) {
    test::put<std::int32_t>(s, i + 1, false);
    for (double c : xyz[i]) test::put<double>(s, c, false);
  }
  s += "\n$EndNodes\n$Elements\n2\n";
  for (int v : {15, 1, 1}) test::put<std::int32_t>(s, v, false);  // one point element, 1 tag
  for (int v : {1, 0, 1}) test::put<std::int32_t>(s, v, false);
  for (int v : {4, 1, 2}) test::put<std::int32_t>(s, v, false);   // one tet, 2 tags
  for (int v : {2, 0, 1, 2, 1, 3, 4}) test::put<std::int32_t>(s, v, false);  // negative order: 2 1 3 4
  s += "\n$EndElements\n";
  const mesh::TetMesh m = mesh::loadMesh(d.write("b.msh", s));
  EXPECT_EQ(m.tets.size(), 1u);
  EXPECT_EQ(m.report.skippedElements, 1u);
  EXPECT_EQ(m.report.flippedTets, 1u);
}

TEST(ReadGmsh, UndefinedNodeIdIsAnError) {
  test::TempDir d;
  std::string s = "$MeshFormat\n2.2 0 8\n$EndMeshFormat\n$Nodes\n4\n";
  for (int i = 0; i < 4; ++i) s += std::to_string(i + 1) + " " + kCorners[i] + "\n";
  s += "$EndNodes\n$Elements\n1\n1 4 0 1 2 3 99\n$EndElements\n";
  EXPECT_THAT(test::loadError(d.write("u.msh", s)), HasSubstr("u.msh:13: tetrahedron 0 uses node id 99 which no node defines"));
}

TEST(ReadGmsh, UnknownElementTypeIsAnError) {
  test::TempDir d;
  std::string s = "$MeshFormat\n2.2 0 8\n$EndMeshFormat\n$Nodes\n1\n1 0 0 0\n$EndNodes\n$Elements\n1\n1 777 0 1\n$EndElements\n";
  EXPECT_THAT(test::loadError(d.write("t.msh", s)), HasSubstr("t.msh:10: unknown gmsh element type 777"));
}

TEST(ReadGmsh, HugeBinaryNodeCountFailsFast) {
  test::TempDir d;
  std::string s = "$MeshFormat\n2.2 1 8\n";
  test::put<std::int32_t>(s, 1, false);
  s += "\n$EndMeshFormat\n$Nodes\n2147483647\n";
  EXPECT_THAT(test::loadError(d.write("h.msh", s)), HasSubstr("h.msh:6: the header claims 2147483647 node count"));
}

TEST(ReadGmsh, Version41WrongBlockTotalIsAnError) {
  test::TempDir d;
  std::string s = "$MeshFormat\n4.1 0 8\n$EndMeshFormat\n$Nodes\n1 5 1 4\n3 1 0 4\n1\n2\n3\n4\n";
  for (int i = 0; i < 4; ++i) s += std::string(kCorners[i]) + "\n";
  s += "$EndNodes\n";
  EXPECT_THAT(test::loadError(d.write("w.msh", s)), HasSubstr("claims 5 nodes but the blocks hold 4"));
}
