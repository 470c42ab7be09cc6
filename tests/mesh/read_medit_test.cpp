#include "load_mesh.h"

#include "temp_files.h"

#include <gmock/gmock.h>

using ::testing::HasSubstr;
using namespace mfem;

namespace {
const std::string kHead = "MeshVersionFormatted 1\nDimension 3\nVertices\n4\n0 0 0 0\n1 0 0 0\n0 1 0 0\n0 0 1 0\n";
}

TEST(ReadMedit, OneBasedWithSkippedTriangles) {
  test::TempDir d;
  const mesh::TetMesh m = mesh::loadMesh(d.write("a.mesh", kHead + "Triangles\n1\n1 2 3 0\nTetrahedra\n1\n1 2 3 4 0\n End"));
  EXPECT_EQ(m.tets.size(), 1u);
  EXPECT_EQ(m.report.skippedElements, 1u);
}

TEST(ReadMedit, ZeroIndexIsOutOfRangeForOneBased) {
  test::TempDir d;
  EXPECT_THAT(test::loadError(d.write("z.mesh", kHead + "Tetrahedra\n1\n0 1 2 3 0\nEnd\n")),
              HasSubstr("z.mesh:11: tetrahedron 0 uses vertex 0 but the file has 4 vertices (1-based)"));
}

TEST(ReadMedit, UnknownKeywordIsAnError) {
  test::TempDir d;
  EXPECT_THAT(test::loadError(d.write("k.mesh", kHead + "Bogus\n1\n")), HasSubstr("k.mesh:9: unknown .mesh keyword 'Bogus'"));
}

TEST(ReadMedit, TruncatedTetrahedraIsAnError) {
  test::TempDir d;
  EXPECT_THAT(test::loadError(d.write("t.mesh", kHead + "Tetrahedra\n1\n1 2 3")), HasSubstr("t.mesh:"));
}
