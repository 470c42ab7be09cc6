// Surfaces through TetGen (src/mesh/tetrahedralize.cpp and the surface readers).
#include "tetrahedralize.h"

#include "binary_bytes.h"
#include "datasets.h"
#include "mesh_stats.h"
#include "temp_files.h"

#include <gmock/gmock.h>

using ::testing::HasSubstr;
using namespace mfem;

namespace {

const int kQuads[6][4] = {{0, 4, 6, 2}, {1, 3, 7, 5}, {0, 1, 5, 4}, {2, 6, 7, 3}, {0, 2, 3, 1}, {4, 5, 7, 6}};
glm::dvec3 corner(int c) { return {c & 1, (c >> 1) & 1, (c >> 2) & 1}; }
std::string xyz(int c) {
  const glm::dvec3 p = corner(c);
  return std::to_string(int(p.x)) + " " + std::to_string(int(p.y)) + " " + std::to_string(int(p.z));
}

void expectUnitCube(const mesh::TetMesh& m) {
  constexpr double kTol = 1e-9;  // TetGen fills the cube exactly; rounding only
  EXPECT_NEAR(mesh::meshVolume(m), 1.0, kTol);
  EXPECT_EQ(m.report.flippedTets, 0u);
  EXPECT_EQ(m.report.connectedParts, 1u);
  EXPECT_GE(m.position.size(), 8u);
}

std::string cubeStlBinary(const std::string& header) {
  std::string s = header;
  s.resize(80, ' ');
  test::put<std::uint32_t>(s, 12, false);
  for (const auto& q : kQuads)
    for (const auto& tri : {std::array<int, 3>{q[0], q[1], q[2]}, std::array<int, 3>{q[0], q[2], q[3]}}) {
      for (int k = 0; k < 3; ++k) test::put<float>(s, 0.f, false);
      for (int c : tri)
        for (int k = 0; k < 3; ++k) test::put<float>(s, static_cast<float>(corner(c)[k]), false);
      test::put<std::uint16_t>(s, 0, false);
    }
  return s;
}

}  // namespace

TEST(Tetrahedralize, ObjWithCrlfQuadsSlashFormsAndTrailingNul) {
  test::TempDir d;
  std::string s = "# cube\r\no cube\r\n";
  for (int c = 0; c < 8; ++c) s += "v " + xyz(c) + "\r\n";
  s += "vt 0 0\r\nvn 0 0 1\r\n";
  for (int f = 0; f < 6; ++f) {
    s += "f";
    for (int k = 0; k < 4; ++k) s += " " + std::to_string(kQuads[f][k] + 1) + (f % 3 == 0 ? "/1" : f % 3 == 1 ? "//1" : "/1/1");
    s += "\r\n";
  }
  s += "\n\n";
  s.push_back('\0');
  expectUnitCube(mesh::loadMesh(d.write("cube.obj", s)));
}

TEST(Tetrahedralize, PolygonOff) {
  test::TempDir d;
  std::string s = "OFF\n# a cube\n8 6 12\n";
  for (int c = 0; c < 8; ++c) s += xyz(c) + "\n";
  for (const auto& q : kQuads) s += "4 " + std::to_string(q[0]) + " " + std::to_string(q[1]) + " " + std::to_string(q[2]) + " " + std::to_string(q[3]) + " 255 0 0\n";
  expectUnitCube(mesh::loadMesh(d.write("cube.off", s)));
}

TEST(Tetrahedralize, PlyAsciiAndBinary) {
  test::TempDir d;
  const std::string head = "element vertex 8\nproperty float x\nproperty float y\nproperty float z\nproperty uchar red\n"
                           "element face 6\nproperty list uchar int vertex_indices\nend_header\n";
  std::string a = "ply\nformat ascii 1.0\ncomment tiny\n" + head;
  for (int c = 0; c < 8; ++c) a += xyz(c) + " 7\n";
  for (const auto& q : kQuads) a += "4 " + std::to_string(q[0]) + " " + std::to_string(q[1]) + " " + std::to_string(q[2]) + " " + std::to_string(q[3]) + "\n";
  expectUnitCube(mesh::loadMesh(d.write("a.ply", a)));
  std::string b = "ply\nformat binary_little_endian 1.0\n" + head;
  for (int c = 0; c < 8; ++c) {
    for (int k = 0; k < 3; ++k) test::put<float>(b, static_cast<float>(corner(c)[k]), false);
    test::put<std::uint8_t>(b, 7, false);
  }
  for (const auto& q : kQuads) {
    test::put<std::uint8_t>(b, 4, false);
    for (int v : q) test::put<std::int32_t>(b, v, false);
  }
  expectUnitCube(mesh::loadMesh(d.write("b.ply", b)));
}

TEST(Tetrahedralize, BinaryStlWhoseHeaderSaysSolid) {
  test::TempDir d;
  expectUnitCube(mesh::loadMesh(d.write("cube.stl", cubeStlBinary("solid cube exported as binary"))));
}

TEST(Tetrahedralize, AsciiStl) {
  test::TempDir d;
  std::string s = "solid cube\n";
  for (const auto& q : kQuads)
    for (const auto& tri : {std::array<int, 3>{q[0], q[1], q[2]}, std::array<int, 3>{q[0], q[2], q[3]}}) {
      s += "facet normal 0 0 0\nouter loop\n";
      for (int c : tri) s += "vertex " + xyz(c) + "\n";
      s += "endloop\nendfacet\n";
    }
  expectUnitCube(mesh::loadMesh(d.write("cube.stl", s + "endsolid cube\n")));
}

TEST(Tetrahedralize, BunnyStlFillsItsEnclosedVolume) {
  MFEM_REQUIRE_SHARED("bunny_sofa/Bunny.stl", path);
  const mesh::TetMesh m = mesh::loadMesh(path, {2.0, 0.0});
  constexpr double kVolumeRelTol = 2e-3;  // SOURCE.md: enclosed volume 218.3
  EXPECT_NEAR(mesh::meshVolume(m), 218.3, kVolumeRelTol * 218.3);
  EXPECT_GE(m.position.size(), 1366u);  // at least the welded surface vertices
  EXPECT_EQ(m.report.connectedParts, 1u);
}

TEST(Tetrahedralize, ArmadilloObjFillsItsEnclosedVolume) {
  MFEM_REQUIRE_SHARED("armadillo_sofa/Armadillo_verysimplified.obj", path);
  const mesh::TetMesh m = mesh::loadMesh(path, {2.0, 0.0});
  constexpr double kVolumeRelTol = 2e-3;  // SOURCE.md: enclosed volume 229.6
  EXPECT_NEAR(mesh::meshVolume(m), 229.6, kVolumeRelTol * 229.6);
  EXPECT_GE(m.position.size(), 531u);
}

TEST(Tetrahedralize, MaxVolumeBoundRefines) {
  test::TempDir d;
  const auto p = d.write("cube.stl", cubeStlBinary("cube"));
  const mesh::TetMesh coarse = mesh::loadMesh(p), fine = mesh::loadMesh(p, {1.5, 0.001});
  EXPECT_GT(fine.tets.size(), 1000u);  // 1 m^3 in tets of at most 0.001 m^3
  EXPECT_LT(coarse.tets.size(), fine.tets.size());
}

TEST(Tetrahedralize, OpenSurfaceIsACleanError) {
  test::TempDir d;
  std::string s = cubeStlBinary("open");
  s.resize(s.size() - 50);                   // drop one triangle: a hole
  s.replace(80, 4, std::string("\x0b\0\0\0", 4));  // 11 triangles
  EXPECT_THAT(test::loadError(d.write("open.stl", s)), HasSubstr("open.stl:0: TetGen"));
}

TEST(Tetrahedralize, SelfIntersectingSharedSurfaceIsACleanError) {
  MFEM_REQUIRE_SHARED("liver/liver-smooth.obj", path);  // TetGen 1.5 rejects it (touching facets)
  EXPECT_THAT(test::loadError(path), HasSubstr("TetGen"));
}

TEST(Tetrahedralize, BadOptionsAreErrors) {
  test::TempDir d;
  const auto p = d.write("cube.stl", cubeStlBinary("cube"));
  EXPECT_THAT(test::loadError(p, {0.5, 0.0}), HasSubstr("quality bound must be >= 1.1"));
  EXPECT_THAT(test::loadError(p, {1.5, -1.0}), HasSubstr("maximum volume must be >= 0"));
}
