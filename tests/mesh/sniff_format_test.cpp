#include "sniff_format.h"

#include <gtest/gtest.h>

using namespace mfem::mesh;

TEST(SniffFormat, ContentNotExtension) {
  EXPECT_EQ(sniffFormat("<VTKFile type=\"UnstructuredGrid\">", "Bunny.vtk"), Format::Vtu);
  EXPECT_EQ(sniffFormat("# vtk DataFile Version 3.0\n", "x.vtu"), Format::VtkLegacy);
  EXPECT_EQ(sniffFormat("tet 4 1\n", "x.off"), Format::QuartetTet);
  EXPECT_EQ(sniffFormat("# comment\ntet 4 1\n", "x"), Format::QuartetTet);
  EXPECT_EQ(sniffFormat("4 1\n0 0 0 1\n", "x.tet"), Format::HaptOff);
  EXPECT_EQ(sniffFormat("OFF\n8 6 12\n", "x.off"), Format::OffSurface);
  EXPECT_EQ(sniffFormat("$NOD\n4\n", "x"), Format::Gmsh);
  EXPECT_EQ(sniffFormat("$MeshFormat\n2.2 0 8\n", "x"), Format::Gmsh);
  EXPECT_EQ(sniffFormat("MeshVersionFormatted 1\n", "x"), Format::Medit);
  EXPECT_EQ(sniffFormat("ply\nformat ascii 1.0\n", "x"), Format::Ply);
  EXPECT_EQ(sniffFormat("solid x\nfacet normal", "x"), Format::Stl);
  EXPECT_EQ(sniffFormat("o liver\r\nv 1 2 3\r\n", "x"), Format::Obj);
  EXPECT_EQ(sniffFormat("1180  3  0  0\n", "a.node"), Format::TetGen);
  EXPECT_EQ(sniffFormat("3717 4 0\n", "a"), Format::TetGen);
  EXPECT_EQ(sniffFormat("garbage\n", "a.tet"), Format::Unknown);
  EXPECT_EQ(sniffFormat("", "a.tet"), Format::Unknown);
}

TEST(SniffFormat, BinaryStlIsDecidedBySizeEvenWithSolidHeader) {
  std::string s = "solid but binary";
  s.resize(80, ' ');
  s += std::string("\x01\0\0\0", 4) + std::string(50, '\0');
  EXPECT_EQ(sniffFormat(s, "x.stl"), Format::Stl);
  EXPECT_EQ(formatName(Format::Stl), std::string("STL surface"));
}
