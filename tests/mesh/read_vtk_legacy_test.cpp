#include "load_mesh.h"

#include "binary_bytes.h"
#include "temp_files.h"

#include <gmock/gmock.h>

using ::testing::HasSubstr;
using namespace mfem;

namespace {
// Binary big-endian legacy file: 5 points (one unused), a line cell and a tet, point scalars.
std::string binaryVtk() {
  std::string s = "# vtk DataFile Version 3.0\n\nBINARY\nDATASET UNSTRUCTURED_GRID\nFIELD FieldData 1\nT 1 1 float\n";
  test::put<float>(s, 7.0f, true);
  s += "\nPOINTS 5 float\n";
  for (float c : {0.f, 0.f, 0.f, 1.f, 0.f, 0.f, 0.f, 1.f, 0.f, 0.f, 0.f, 1.f, 5.f, 5.f, 5.f}) test::put<float>(s, c, true);
  s += "\nCELLS 2 8\n";
  for (int v : {2, 0, 1, 4, 0, 1, 2, 3}) test::put<std::int32_t>(s, v, true);
  s += "\nCELL_TYPES 2\n";
  for (int v : {3, 10}) test::put<std::int32_t>(s, v, true);
  s += "\nPOINT_DATA 5\nSCALARS s double 1\nLOOKUP_TABLE default\n";
  for (double v : {0.5, 1.5, 2.5, 3.5, 4.5}) test::put<double>(s, v, true);
  return s + "\n";
}
}  // namespace

TEST(ReadVtkLegacy, BinaryBigEndianWithFieldMixedCellsAndScalars) {
  test::TempDir d;
  const mesh::TetMesh m = mesh::loadMesh(d.write("b.vtk", binaryVtk()));
  EXPECT_EQ(m.tets.size(), 1u);
  EXPECT_EQ(m.report.skippedElements, 1u);
  EXPECT_EQ(m.report.droppedVertices, 1u);
  EXPECT_EQ(m.scalar, (std::vector<double>{0.5, 1.5, 2.5, 3.5}));
}

TEST(ReadVtkLegacy, TruncatedBinaryIsAnError) {
  test::TempDir d;
  std::string s = binaryVtk();
  s.resize(s.find("CELLS") + 20);
  EXPECT_THAT(test::loadError(d.write("t.vtk", s)), HasSubstr("t.vtk:10:"));
}

TEST(ReadVtkLegacy, AsciiCellCountMismatchIsAnError) {
  test::TempDir d;
  const std::string s = "# vtk DataFile Version 2.0\nx\nASCII\nDATASET UNSTRUCTURED_GRID\nPOINTS 4 float\n"
                        "0 0 0 1 0 0 0 1 0 0 0 1\nCELLS 1 5\n4 0 1 2 3\nCELL_TYPES 2\n10\n10\n";
  EXPECT_THAT(test::loadError(d.write("c.vtk", s)), HasSubstr("1 cells but 2 cell types"));
}

TEST(ReadVtkLegacy, TetWithWrongIdCountIsAnError) {
  test::TempDir d;
  const std::string s = "# vtk DataFile Version 2.0\nx\nASCII\nDATASET UNSTRUCTURED_GRID\nPOINTS 4 float\n"
                        "0 0 0 1 0 0 0 1 0 0 0 1\nCELLS 1 4\n3 0 1 2\nCELL_TYPES 1\n10\n";
  EXPECT_THAT(test::loadError(d.write("w.vtk", s)), HasSubstr("w.vtk:8: cell 0 of type 10 has 3 point ids, expected 4"));
}

TEST(ReadVtkLegacy, StructuredGridIsRefused) {
  test::TempDir d;
  EXPECT_THAT(test::loadError(d.write("s.vtk", "# vtk DataFile Version 2.0\nx\nASCII\nDATASET STRUCTURED_POINTS\n")),
              HasSubstr("s.vtk:4: only DATASET UNSTRUCTURED_GRID"));
}
