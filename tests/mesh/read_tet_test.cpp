// Quartet .tet and HAPT tetrahedral .off (src/mesh/read_tet.cpp), including the text-level error classes.
#include "load_mesh.h"
#include "temp_files.h"

#include <gmock/gmock.h>

#include <chrono>

using ::testing::HasSubstr;
using namespace mfem;

TEST(ReadTet, ScalarColumnIsRead) {
  test::TempDir d;
  const mesh::TetMesh m = mesh::loadMesh(d.write("s.tet", test::cubeTet(" 0.5")));
  ASSERT_EQ(m.scalar.size(), 8u);
  EXPECT_EQ(m.scalar[3], 0.5);
}

TEST(ReadTet, CommentsAndBlankLinesAreSkipped) {
  test::TempDir d;
  std::string s = test::cubeTet();
  s.insert(s.find('\n') + 1, "# a comment\n\n   \n");
  EXPECT_EQ(mesh::loadMesh(d.write("c.tet", "# header comment\n" + s)).tets.size(), 5u);
}

TEST(ReadTet, ScalarIsAllOrNone) {
  test::TempDir d;
  std::string s = test::cubeTet();
  s.replace(s.find("0 0 0\n"), 6, "0 0 0 7\n");
  EXPECT_THAT(test::loadError(d.write("mixed.tet", s)), HasSubstr("mixed.tet:3: vertex 1 has 3 numbers, expected 4"));
}

TEST(ReadTet, NonNumericValueNamesTheLine) {
  test::TempDir d;
  std::string s = test::cubeTet();
  s.replace(s.find("1 0 0\n"), 6, "1 abc 0\n");
  EXPECT_THAT(test::loadError(d.write("nan.tet", s)), HasSubstr("nan.tet:3: expected a number for y, found 'abc'"));
}

TEST(ReadTet, PartlyNumericTokenIsRejected) {
  test::TempDir d;
  std::string s = test::cubeTet();
  s.replace(s.find("1 0 0\n"), 6, "1 0.5x 0\n");
  EXPECT_THAT(test::loadError(d.write("x.tet", s)), HasSubstr("x.tet:3: expected a number for y, found '0.5x'"));
}

TEST(ReadTet, NonFiniteCoordinateIsAnError) {
  test::TempDir d;
  for (const char* bad : {"nan", "inf", "-inf", "1e999"}) {
    std::string s = test::cubeTet();
    s.replace(s.find("1 0 0\n"), 6, std::string("1 ") + bad + " 0\n");
    const std::string err = test::loadError(d.write("inf.tet", s));
    EXPECT_THAT(err, HasSubstr("inf.tet:3:")) << bad;
    EXPECT_TRUE(err.find("non-finite") != std::string::npos || err.find("out of range") != std::string::npos) << err;
  }
}

TEST(ReadTet, TruncatedFileNamesTheEnd) {
  test::TempDir d;
  std::string s = test::cubeTet();
  s.insert(s.find('\n') + 1, "# long enough that the header's counts still fit in the file size\n");
  s.resize(s.rfind("6 2 7 4"));
  EXPECT_THAT(test::loadError(d.write("cut.tet", s)), HasSubstr("cut.tet:15: unexpected end of file (truncated?)"));
}

TEST(ReadTet, TooFewTetsClaimedIsAWrongCount) {
  test::TempDir d;
  std::string s = test::cubeTet();
  s.replace(0, 7, "tet 8 4");
  EXPECT_THAT(test::loadError(d.write("count.tet", s)), HasSubstr("count.tet:14: unexpected data after the 4 tetrahedra"));
}

TEST(ReadTet, HugeClaimedCountFailsFast) {
  test::TempDir d;
  const auto t0 = std::chrono::steady_clock::now();
  const std::string err = test::loadError(d.write("huge.tet", "tet 2147483648 2147483648\n0 0 0\n"));
  const double s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  EXPECT_THAT(err, HasSubstr("huge.tet:1: the header claims 2147483648 vertices but only"));
  constexpr double kFastSeconds = 0.5;  // allocating 2^31 vertices would take far longer (or fail)
  EXPECT_LT(s, kFastSeconds);
}

TEST(ReadTet, GiganticLineIsRefused) {
  test::TempDir d;
  const std::string s = "tet 1 1\n" + std::string(3 << 20, '1') + "\n";
  EXPECT_THAT(test::loadError(d.write("long.tet", s)), HasSubstr("long.tet:2: line longer than"));
}

TEST(ReadTet, NegativeCountIsAnError) {
  test::TempDir d;
  EXPECT_THAT(test::loadError(d.write("neg.tet", "tet -1 5\n")), HasSubstr("neg.tet:1: negative vertex count"));
}

TEST(ReadHaptOff, VerticesCarryTheScalar) {
  test::TempDir d;
  const std::string s = "4 1\n0 0 0 0.1\n1 0 0 0.2\n0 1 0 0.3\n0 0 1 0.4\n0 1 2 3\n";
  const mesh::TetMesh m = mesh::loadMesh(d.write("tet.off", s));
  EXPECT_EQ(m.tets.size(), 1u);
  EXPECT_EQ(m.scalar, (std::vector<double>{0.1, 0.2, 0.3, 0.4}));
}

TEST(ReadHaptOff, IndexOutOfRangeNamesTheLine) {
  test::TempDir d;
  const std::string s = "4 1\n0 0 0 0\n1 0 0 0\n0 1 0 0\n0 0 1 0\n0 1 2 9\n";
  EXPECT_THAT(test::loadError(d.write("bad.off", s)), HasSubstr("bad.off:6: tetrahedron 0 uses vertex 9 but the file has 4 vertices"));
}
