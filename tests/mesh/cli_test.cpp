// The meshless-mesh tool: output lines and exit codes (tests/mesh/CMakeLists.txt passes its path).
#include "load_mesh.h"

#include "datasets.h"
#include "temp_files.h"

#include <gmock/gmock.h>

#include <array>
#include <cstdio>
#include <sys/wait.h>

using ::testing::HasSubstr;
using namespace mfem;

namespace {

struct CliRun {
  int code;
  std::string out;  // stdout and stderr together
};

CliRun run(const std::string& args) {
  const std::string cmd = std::string("'") + MESHLESS_MESH_EXE + "' " + args + " 2>&1";
  FILE* p = ::popen(cmd.c_str(), "r");
  CliRun r{-1, ""};
  if (!p) return r;
  std::array<char, 4096> buf;
  while (const std::size_t n = std::fread(buf.data(), 1, buf.size(), p)) r.out.append(buf.data(), n);
  const int status = ::pclose(p);
  r.code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  return r;
}

}  // namespace

TEST(Cli, InfoPrintsCountsAndFixes) {
  MFEM_REQUIRE_SHARED("raptor/raptorTetra_19409.vtu", path);
  const CliRun r = run("info '" + path.string() + "'");
  EXPECT_EQ(r.code, 0) << r.out;
  for (const char* line : {"vertices: 5990\n", "tetrahedra: 19409\n", "scalar: no\n", "dropped vertices: 2\n", "flipped: 0\n",
                           "skipped elements: 0\n", "parts: 1\n", "bbox: ", "volume: 27.4"})
    EXPECT_THAT(r.out, HasSubstr(line));
}

TEST(Cli, BadInputExitsOneWithTheErrorOnStderr) {
  test::TempDir d;
  const auto p = d.write("bad.tet", "tet 4 1\n0 0 0\n1 0 0\n0 1 0\n0 0 1\n0 1 2 4\n");
  const CliRun r = run("info '" + p.string() + "'");
  EXPECT_EQ(r.code, 1);
  EXPECT_THAT(r.out, HasSubstr("bad.tet:6: tetrahedron 0 uses vertex 4"));
}

TEST(Cli, UsageErrorsExitTwo) {
  EXPECT_EQ(run("").code, 2);
  EXPECT_EQ(run("frobnicate x").code, 2);
  EXPECT_EQ(run("beam 4 4 x 1 1 1 out.tet").code, 2);
  EXPECT_EQ(run("info a b").code, 2);
  EXPECT_EQ(run("info --bogus a").code, 2);
}

TEST(Cli, BeamAndConvertWriteLoadableTet) {
  test::TempDir d;
  const auto beam = d.path() / "beam.tet", copy = d.path() / "copy.tet";
  EXPECT_EQ(run("beam 4 4 11 0.3 0.3 1.0 '" + beam.string() + "'").code, 0);
  EXPECT_EQ(run("convert '" + beam.string() + "' '" + copy.string() + "'").code, 0);
  const mesh::TetMesh m = mesh::loadMesh(copy);
  EXPECT_EQ(m.position.size(), 176u);
  EXPECT_EQ(m.tets.size(), 450u);
  const CliRun r = run("info '" + copy.string() + "'");
  EXPECT_THAT(r.out, HasSubstr("vertices: 176\ntetrahedra: 450\nscalar: no\n"));
  EXPECT_EQ(run("beam 1 4 11 0.3 0.3 1.0 '" + beam.string() + "'").code, 1);  // invalid lattice: bad input
}

TEST(Cli, LiverMatchesTheCommittedData) {
  test::TempDir d;
  const auto out = d.path() / "liver.tet";
  ASSERT_EQ(run("liver '" + out.string() + "'").code, 0);
  const mesh::TetMesh fresh = mesh::loadMesh(out), committed = mesh::loadMesh(test::projectDataDir() / "liver.tet");
  EXPECT_EQ(fresh.position, committed.position);  // deterministic, and data/liver.tet is up to date
  EXPECT_EQ(fresh.tets, committed.tets);
  EXPECT_EQ(fresh.scalar, committed.scalar);
}
