// meshless-fem must fail with a message naming what is wrong (file:line for shaders and meshes,
// the key for parameters) and the documented exit status: 1 failed run, 2 usage error.
#include "run_app.h"
#include "temp_dir.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <unistd.h>

namespace mfem::test {
namespace {

namespace fs = std::filesystem;

const std::string kBeam = std::string(MFEM_DATA_DIR) + "/scenes/beam.json";
const std::string kCpu = " --headless --backend cpu --frames 1";
const std::string kGpu = " --headless --backend gpu --frames 1";

// A copy of shaders/ with `line` inserted before line `at` (1-based) of `rel`; "" removes the file.
fs::path shaderCopy(const TempDir& dir, const std::string& rel, int at, const std::string& line) {
  const fs::path copy = dir.path() / "shaders";
  fs::copy(MFEM_SHADER_DIR, copy, fs::copy_options::recursive);
  if (line.empty()) {
    fs::remove(copy / rel);
    return copy;
  }
  std::ifstream in(copy / rel);
  std::ostringstream out;
  std::string l;
  for (int n = 1; std::getline(in, l); ++n) out << (n == at ? line + "\n" : "") << l << '\n';
  in.close();
  std::ofstream(copy / rel, std::ios::trunc) << out.str();
  return copy;
}

// Runs the beam on the GPU backend with shaderCopy(rel, at, line) and expects exit 1 naming `expected`.
void expectShaderFailure(const std::string& rel, int at, const std::string& line, const std::string& expected) {
  TempDir dir("cli");
  const fs::path shaders = shaderCopy(dir, rel, at, line);
  const RunResult r = runApp(kBeam + kGpu + " --shader-dir " + shaders.string());
  EXPECT_EQ(r.status, 1) << r.output;
  EXPECT_NE(r.output.find(expected), std::string::npos) << r.output;
}

TEST(CliFailures, BrokenShaderNamesFileAndLine) {
  expectShaderFailure("sim/strain.vert", 3, "this is not GLSL;", "strain.vert:3");
}

TEST(CliFailures, BrokenIncludedShaderNamesTheIncludedFile) {
  expectShaderFailure("common/elasticity.glsl", 2, "vec3 broken = ;", "elasticity.glsl:2");
}

TEST(CliFailures, MissingShaderNamesThePath) { expectShaderFailure("sim/force.vert", 0, "", "force.vert"); }

TEST(CliFailures, SceneThatIsAFolderOrNotJsonExitsOne) {
  TempDir dir("cli");
  fs::create_directories(dir.path() / "folder.json");
  const fs::path garbage = dir.write("garbage.json", "{ \"mesh\": \"../beam.tet\", \"material\": { \"E\": ");
  for (const fs::path& p : {dir.path() / "folder.json", garbage}) {
    const RunResult r = runApp(p.string() + kCpu);
    EXPECT_EQ(r.status, 1) << p << ": " << r.output;
    EXPECT_NE(r.output.find(p.filename().string()), std::string::npos) << r.output;
  }
}

TEST(CliFailures, UnreadableSceneExitsOne) {
  if (geteuid() == 0) GTEST_SKIP() << "running as root: a mode-000 file is still readable";
  TempDir dir("cli");
  const fs::path p = dir.write("locked.json", "{}");
  fs::permissions(p, fs::perms::none);
  const RunResult r = runApp(p.string() + kCpu);
  EXPECT_EQ(r.status, 1) << r.output;
  EXPECT_NE(r.output.find("locked.json"), std::string::npos) << r.output;
}

TEST(CliFailures, OutOfRangeParametersOnTheCommandLineExitOneNamingTheKey) {
  for (const std::string set : {"material.E=0", "material.E=-5", "material.nu=0.5", "material.nu=-0.1", "dt=0",
                                "dt=-0.01", "material.E=nan"}) {
    const RunResult r = runApp(kBeam + kCpu + " --set " + set);
    EXPECT_EQ(r.status, 1) << set << ": " << r.output;
    EXPECT_NE(r.output.find(set.substr(0, set.find('='))), std::string::npos) << set << ": " << r.output;
  }
}

TEST(CliFailures, OutOfRangeParametersInASceneFileExitOneNamingTheKey) {
  TempDir dir("cli");
  const std::string mesh = std::string(MFEM_DATA_DIR) + "/beam.tet";
  for (const auto& [key, json] : std::initializer_list<std::pair<std::string, std::string>>{
           {"material.E", R"("material": {"E": 0})"}, {"material.nu", R"("material": {"nu": 0.5})"},
           {"material.nu", R"("material": {"nu": -0.2})"}, {"dt", R"("dt": 0)"}, {"dt", R"("dt": -1)"}}) {
    const fs::path p = dir.write("bad.json", "{\"mesh\": \"" + mesh + "\", " + json + "}");
    const RunResult r = runApp(p.string() + kCpu);
    EXPECT_EQ(r.status, 1) << json << ": " << r.output;
    EXPECT_NE(r.output.find(key), std::string::npos) << json << ": " << r.output;
    EXPECT_NE(r.output.find("bad.json"), std::string::npos) << json << ": " << r.output;
  }
}

TEST(CliFailures, UsageErrorsExitTwo) {
  for (const std::string args : {"--frames -3", "--size 0x0", "--backend", "--set", "a.tet b.tet"}) {
    const RunResult r = runApp(args);
    EXPECT_EQ(r.status, 2) << args << ": " << r.output;
    EXPECT_NE(r.output.find("meshless-fem"), std::string::npos) << args << ": " << r.output;
  }
}

}  // namespace
}  // namespace mfem::test
