#include "write_tet.h"

#include "generate_beam.h"
#include "load_mesh.h"
#include "temp_files.h"

#include <gtest/gtest.h>

#include <sstream>

using namespace mfem;

TEST(WriteTet, RoundTripIsExact) {
  test::TempDir d;
  mesh::TetMesh m = mesh::generateBeam(3, 3, 4, 0.1, 0.2, 0.7);  // 0.1 and 0.7 are not exact in binary
  m.scalar.resize(m.position.size());
  for (std::size_t i = 0; i < m.scalar.size(); ++i) m.scalar[i] = 1.0 / static_cast<double>(i + 3);
  const auto p = d.path() / "rt.tet";
  mesh::writeTet(m, p);
  const mesh::TetMesh r = mesh::loadMesh(p);
  EXPECT_EQ(r.position, m.position);
  EXPECT_EQ(r.tets, m.tets);
  EXPECT_EQ(r.scalar, m.scalar);
}

TEST(WriteTet, PlainQuartetWithoutScalar) {
  const mesh::TetMesh m = mesh::generateBeam(2, 2, 2, 1, 1, 1);
  std::ostringstream out;
  mesh::writeTet(m, out);
  std::istringstream in(out.str());
  std::string line;
  std::getline(in, line);
  EXPECT_EQ(line, "tet 8 5");
  std::getline(in, line);
  EXPECT_EQ(line, "0 0 0");
}

TEST(WriteTet, UnwritablePathIsAMeshError) {
  const mesh::TetMesh m = mesh::generateBeam(2, 2, 2, 1, 1, 1);
  EXPECT_THROW(mesh::writeTet(m, std::filesystem::path("/nonexistent-dir/x.tet")), mesh::MeshError);
}
