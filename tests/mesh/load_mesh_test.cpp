// loadMesh over every real mesh in shared/data: counts after the fix pass as SOURCE.md states them.
#include "load_mesh.h"

#include "datasets.h"
#include "temp_files.h"
#include "mesh_stats.h"
#include "sniff_format.h"
#include "file_bytes.h"

#include <gtest/gtest.h>

#include <chrono>
#include <cmath>
#include <cstdio>

using namespace mfem;

namespace {

struct Expected {
  const char* file;
  mesh::Format format;
  std::size_t vertices, tets, dropped, skipped, reduced;
  double volume;  // SOURCE.md's volume (to its printed digits)
  bool scalar;
};

// From each dataset's SOURCE.md ("Verified counts"): vertices after dropping unused ones.
const Expected kDatasets[] = {
    {"liver/liver.msh", mesh::Format::Gmsh, 181, 596, 0, 0, 0, 36.56, false},
    {"liver/liver2.msh", mesh::Format::Gmsh, 507, 1493, 0, 71 + 860, 0, 1.125, false},
    {"spx/spx.vtk", mesh::Format::VtkLegacy, 2896, 12936, 0, 0, 0, 118.38, true},
    {"raptor/raptorTetra_19409.vtu", mesh::Format::Vtu, 5990, 19409, 2, 0, 0, 27.49, false},
    {"raptor/raptorTetra_12580.vtu", mesh::Format::Vtu, 4103, 12580, 1, 0, 0, 27.37, false},
    {"raptor/raptorTetra_8418.vtu", mesh::Format::Vtu, 2993, 8418, 3, 0, 0, 27.25, false},
    {"armadillo_sofa/Armadillo_Tetra_4406.vtu", mesh::Format::Vtu, 1446, 4406, 0, 0, 0, 231.2, false},
    {"armadillo_pbd/armadillo_4k.node", mesh::Format::TetGen, 1180, 3717, 0, 0, 0, 1.860, false},
    {"armadillo_pbd/armadillo_4k.ele", mesh::Format::TetGen, 1180, 3717, 0, 0, 0, 1.860, false},
    {"armadillo_tetwild/armadillo.mesh", mesh::Format::Medit, 18319, 74040, 0, 21264, 0, 0.0682, false},
    {"bunny_sofa/Bunny.vtk", mesh::Format::Vtu, 1911, 5897, 0, 0, 0, 152.45, false},
    {"ossicles/Ossicles.vtu", mesh::Format::Vtu, 1733, 5058, 0, 0, 0, 27.15, false},
    {"tongue/volumetricTongue.vtu", mesh::Format::Vtu, 2238, 10980, 0, 0, 0, 2.448, false},
    {"cylinder_bar/cylinderPDMS12724Vol.vtk", mesh::Format::VtkLegacy, 3668, 12724, 0, 0, 0, 1.0159e-5, false},
    {"sofa_logo_volume/SOFA_volume.vtk", mesh::Format::VtkLegacy, 959, 2564, 0, 4451 + 6057, 0, 208475, false},
    {"gmsh_samples_sofa/cube_low_res.msh", mesh::Format::Gmsh, 26, 44, 0, 0, 0, 343.0, false},
    {"gmsh_samples_sofa/msh4_cube.msh", mesh::Format::Gmsh, 14, 24, 0, 8 + 12 + 24, 0, 1.0, false},
    {"fea_bracket/dataset.vtu", mesh::Format::Vtu, 16468, 56786, 102578 - 16468, 0, 56786, 7.414, false},
    {"vtk_post/post.vtk", mesh::Format::VtkLegacy, 2288, 8750, 0, 0, 0, 27.79, true},
    {"beam_benchmark/b20.node", mesh::Format::TetGen, 189, 480, 0, 0, 0, 0.01, false},
};

class SharedDataset : public ::testing::TestWithParam<Expected> {};

}  // namespace

TEST_P(SharedDataset, LoadsWithStatedCounts) {
  const Expected& e = GetParam();
  MFEM_REQUIRE_SHARED(e.file, path);
  EXPECT_EQ(mesh::sniffFormat(mesh::readFileBytes(path), path), e.format);
  const auto t0 = std::chrono::steady_clock::now();
  const mesh::TetMesh m = mesh::loadMesh(path);
  const double ms = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
  std::printf("[dataset] %s | %s | %zu | %zu | %.1f\n", e.file, mesh::formatName(e.format), m.position.size(), m.tets.size(), ms);
  EXPECT_EQ(m.position.size(), e.vertices);
  EXPECT_EQ(m.tets.size(), e.tets);
  EXPECT_EQ(m.report.droppedVertices, e.dropped);
  EXPECT_EQ(m.report.skippedElements, e.skipped);
  EXPECT_EQ(m.report.reducedQuadraticTets, e.reduced);
  EXPECT_EQ(m.report.flippedTets, 0u);  // SOURCE.md: all positively oriented as stored
  EXPECT_EQ(m.report.connectedParts, 1u);
  EXPECT_EQ(!m.scalar.empty(), e.scalar);
  constexpr double kVolumeRelTol = 2e-3;  // SOURCE.md prints 3-5 significant digits
  EXPECT_NEAR(mesh::meshVolume(m), e.volume, kVolumeRelTol * e.volume);
}

INSTANTIATE_TEST_SUITE_P(All, SharedDataset, ::testing::ValuesIn(kDatasets), [](const auto& info) {
  std::string n = info.param.file;
  for (char& c : n)
    if (!std::isalnum(static_cast<unsigned char>(c))) c = '_';
  return n;
});

TEST(LoadMesh, SpxScalarRangeMatchesSource) {
  MFEM_REQUIRE_SHARED("spx/spx.vtk", path);
  const mesh::TetMesh m = mesh::loadMesh(path);
  const auto [lo, hi] = std::minmax_element(m.scalar.begin(), m.scalar.end());
  constexpr double kTol = 1e-3;  // SOURCE.md: range [0.0, 2.254]
  EXPECT_NEAR(*lo, 0.0, kTol);
  EXPECT_NEAR(*hi, 2.254, kTol);
}

TEST(LoadMesh, PostPressureFieldIsTheScalar) {
  MFEM_REQUIRE_SHARED("vtk_post/post.vtk", path);
  const mesh::TetMesh m = mesh::loadMesh(path);
  const auto [lo, hi] = std::minmax_element(m.scalar.begin(), m.scalar.end());
  constexpr double kTol = 1e-4;  // SOURCE.md: range [0.3554, 1.6412]
  EXPECT_NEAR(*lo, 0.3554, kTol);
  EXPECT_NEAR(*hi, 1.6412, kTol);
}

TEST(LoadMesh, ProjectDataLoads) {
  const mesh::TetMesh liver = mesh::loadMesh(test::projectDataDir() / "liver.tet");
  EXPECT_EQ(liver.position.size(), 1207u);
  EXPECT_EQ(liver.tets.size(), 4331u);
  EXPECT_FALSE(liver.scalar.empty());
  const mesh::TetMesh beam = mesh::loadMesh(test::projectDataDir() / "beam.tet");
  EXPECT_EQ(beam.position.size(), 176u);
  EXPECT_EQ(beam.tets.size(), 450u);
}

TEST(LoadMesh, MissingFileIsAMeshError) {
  EXPECT_THROW(mesh::loadMesh("/nonexistent/mesh.tet"), mesh::MeshError);
}

TEST(LoadMesh, UnknownContentIsAMeshError) {
  test::TempDir d;
  EXPECT_THROW(mesh::loadMesh(d.write("x.tet", "hello world\n")), mesh::MeshError);
  EXPECT_THROW(mesh::loadMesh(d.write("empty.vtu", "")), mesh::MeshError);
}
