#include "load_mesh.h"

#include "binary_bytes.h"
#include "temp_files.h"

#include <gmock/gmock.h>
#include <zlib.h>

using ::testing::HasSubstr;
using namespace mfem;

namespace {

std::string raw(const std::vector<double>& v, const char* type) {
  std::string b;
  for (double x : v) {
    if (std::string(type) == "Float64") test::put<double>(b, x, false);
    else if (std::string(type) == "Float32") test::put<float>(b, static_cast<float>(x), false);
    else if (std::string(type) == "Int64") test::put<std::int64_t>(b, static_cast<std::int64_t>(x), false);
    else if (std::string(type) == "Int32") test::put<std::int32_t>(b, static_cast<std::int32_t>(x), false);
    else test::put<std::uint8_t>(b, static_cast<std::uint8_t>(x), false);
  }
  return b;
}

// VTK's inline binary: header (UInt32 byte count) and data base64-encoded separately.
std::string plainPayload(const std::string& data) {
  std::string h;
  test::put<std::uint32_t>(h, static_cast<std::uint32_t>(data.size()), false);
  return test::base64(h) + test::base64(data);
}

// One zlib block with a UInt64 header [1, blocksize, lastsize, csize]; claimed overrides the sizes.
std::string zlibPayload(const std::string& data, std::uint64_t claimed = 0) {
  uLongf n = compressBound(data.size());
  std::string c(n, '\0');
  compress(reinterpret_cast<Bytef*>(c.data()), &n, reinterpret_cast<const Bytef*>(data.data()), data.size());
  c.resize(n);
  std::string h;
  const std::uint64_t size = claimed ? claimed : data.size();
  for (std::uint64_t v : {std::uint64_t{1}, size, size, std::uint64_t{c.size()}}) test::put<std::uint64_t>(h, v, false);
  return test::base64(h) + test::base64(c);
}

std::string array(const char* type, const char* name, int comps, const char* format, const std::string& body) {
  return std::string("<DataArray type=\"") + type + "\" Name=\"" + name + "\" NumberOfComponents=\"" + std::to_string(comps) +
         "\" format=\"" + format + "\">\n" + body + "\n</DataArray>\n";
}

std::string vtu(const std::string& attrs, const std::string& points, const std::string& cells, const std::string& pointData, int nc = 1) {
  return "<?xml version=\"1.0\"?>\n<VTKFile type=\"UnstructuredGrid\" version=\"0.1\" byte_order=\"LittleEndian\"" + attrs +
         ">\n<UnstructuredGrid>\n<Piece NumberOfPoints=\"4\" NumberOfCells=\"" + std::to_string(nc) + "\">\n<PointData>\n" +
         pointData + "</PointData>\n<Points>\n" + points + "</Points>\n<Cells>\n" + cells + "</Cells>\n</Piece>\n</UnstructuredGrid>\n</VTKFile>\n";
}

const std::vector<double> kXyz = {0, 0, 0, 1, 0, 0, 0, 1, 0, 0, 0, 1};

}  // namespace

TEST(ReadVtu, AsciiWithPointScalar) {
  test::TempDir d;
  const std::string s = vtu("", array("Float32", "Points", 3, "ascii", "0 0 0\n1 0 0\n0 1 0\n0 0 1"),
                            array("Int64", "connectivity", 1, "ascii", "0 1 2 3") + array("Int64", "offsets", 1, "ascii", "4") +
                                array("UInt8", "types", 1, "ascii", "10"),
                            array("Float64", "T", 1, "ascii", "1 2 3 4"));
  const mesh::TetMesh m = mesh::loadMesh(d.write("a.vtu", s));
  EXPECT_EQ(m.tets.size(), 1u);
  EXPECT_EQ(m.scalar, (std::vector<double>{1, 2, 3, 4}));
}

TEST(ReadVtu, Base64Uncompressed) {
  test::TempDir d;
  const std::string s = vtu("", array("Float64", "Points", 3, "binary", plainPayload(raw(kXyz, "Float64"))),
                            array("Int32", "connectivity", 1, "binary", plainPayload(raw({0, 2, 1, 3}, "Int32"))) +
                                array("Int32", "offsets", 1, "binary", plainPayload(raw({4}, "Int32"))) +
                                array("UInt8", "types", 1, "binary", plainPayload(raw({10}, "UInt8"))),
                            "");
  const mesh::TetMesh m = mesh::loadMesh(d.write("b.vtu", s));
  EXPECT_EQ(m.tets.size(), 1u);
  EXPECT_EQ(m.report.flippedTets, 1u);
}

TEST(ReadVtu, ZlibUInt64HeaderInt64QuadraticTet) {
  test::TempDir d;
  std::vector<double> xyz = kXyz;
  for (int i = 0; i < 6; ++i) xyz.insert(xyz.end(), {0.1 * i, 0.1, 0.1});  // 6 mid-edge nodes (positions irrelevant)
  std::string s = vtu(" header_type=\"UInt64\" compressor=\"vtkZLibDataCompressor\"",
                      array("Float32", "Points", 3, "binary", zlibPayload(raw(xyz, "Float32"))),
                      array("Int64", "connectivity", 1, "binary", zlibPayload(raw({0, 1, 2, 3, 4, 5, 6, 7, 8, 9}, "Int64"))) +
                          array("Int64", "offsets", 1, "binary", zlibPayload(raw({10}, "Int64"))) +
                          array("UInt8", "types", 1, "binary", zlibPayload(raw({24}, "UInt8"))),
                      "");
  s.replace(s.find("NumberOfPoints=\"4\""), 18, "NumberOfPoints=\"10\"");
  const mesh::TetMesh m = mesh::loadMesh(d.write("z.vtu", s));
  EXPECT_EQ(m.tets.size(), 1u);
  EXPECT_EQ(m.report.reducedQuadraticTets, 1u);
  EXPECT_EQ(m.report.droppedVertices, 6u);
}

TEST(ReadVtu, ZlibBlockLargerThanItsHeaderIsRefused) {
  test::TempDir d;
  const std::string big(1 << 20, '\0');  // inflates to 1 MiB, header claims 48 bytes
  const std::string s = vtu(" header_type=\"UInt64\" compressor=\"vtkZLibDataCompressor\"",
                            array("Float32", "Points", 3, "binary", zlibPayload(big, 48)), "", "");
  EXPECT_THAT(test::loadError(d.write("bomb.vtu", s)), HasSubstr("bomb.vtu:8: a zlib block inflates beyond the 48 bytes"));
}

TEST(ReadVtu, ZlibHeaderClaimingHugeSizeIsRefused) {
  test::TempDir d;
  const std::string s = vtu(" header_type=\"UInt64\" compressor=\"vtkZLibDataCompressor\"",
                            array("Float32", "Points", 3, "binary", zlibPayload(raw(kXyz, "Float32"), std::uint64_t{1} << 40)), "", "");
  EXPECT_THAT(test::loadError(d.write("huge.vtu", s)), HasSubstr("zlib bomb or corrupt header; refused"));
}

TEST(ReadVtu, InvalidBase64IsAnError) {
  test::TempDir d;
  const std::string s = vtu("", array("Float32", "Points", 3, "binary", "AAAA*AAA"), "", "");
  EXPECT_THAT(test::loadError(d.write("b64.vtu", s)), HasSubstr("b64.vtu:8: invalid base64 data"));
}

TEST(ReadVtu, PointCountMismatchIsAnError) {
  test::TempDir d;
  const std::string s = vtu("", array("Float32", "Points", 3, "ascii", "0 0 0 1 0 0 0 1 0"), "", "");
  EXPECT_THAT(test::loadError(d.write("n.vtu", s)), HasSubstr("n.vtu:8: Points holds 9 values, NumberOfPoints=4 needs 3 per point"));
}

TEST(ReadVtu, MalformedXmlNamesTheLine) {
  test::TempDir d;
  EXPECT_THAT(test::loadError(d.write("x.vtu", "<VTKFile type=\"UnstructuredGrid\">\n<UnstructuredGrid>\n</VTKFile>\n")),
              HasSubstr("x.vtu:2: XML error"));
}
