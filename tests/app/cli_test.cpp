// The program as users launch it: exit codes, messages, headless runs of every shipped scene,
// command-line parameters changing the result, and the window under xvfb-run.
#include "cli_support.h"
#include "mesh/load_mesh.h"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>
#include <stb_image.h>

#include <cmath>
#include <fstream>

using namespace mfem;
using test::runApp;

namespace mfem::test {
Image readPng(const std::filesystem::path& file) {
  Image image;
  int channels = 0;
  unsigned char* data = stbi_load(file.string().c_str(), &image.width, &image.height, &channels, 3);
  if (!data) return {};
  image.rgb.assign(data, data + 3 * std::size_t(image.width) * std::size_t(image.height));
  stbi_image_free(data);
  return image;
}
double greyDeviation(const Image& image) {
  double sum = 0, sum2 = 0;
  const std::size_t n = image.rgb.size() / 3;
  for (std::size_t i = 0; i < n; ++i) {
    const double g = (image.rgb[3 * i] + image.rgb[3 * i + 1] + image.rgb[3 * i + 2]) / 3.0;
    sum += g;
    sum2 += g * g;
  }
  return n ? std::sqrt(std::max(0.0, sum2 / double(n) - (sum / double(n)) * (sum / double(n)))) : 0.0;
}
double meanDifference(const Image& a, const Image& b) {
  if (a.rgb.size() != b.rgb.size() || a.rgb.empty()) return 0.0;
  double sum = 0;
  for (std::size_t i = 0; i < a.rgb.size(); ++i) sum += std::abs(int(a.rgb[i]) - int(b.rgb[i]));
  return sum / double(a.rgb.size());
}
}  // namespace mfem::test

TEST(Cli, BadOptionExitsTwoWithAMessage) {
  const auto r = runApp("--no-such-option");
  EXPECT_EQ(r.status, 2) << r.output;
  EXPECT_NE(r.output.find("--no-such-option"), std::string::npos) << r.output;
  EXPECT_EQ(runApp("--frames 0 --headless").status, 2);
  EXPECT_EQ(runApp("--backend opencl").status, 2);
}

TEST(Cli, HelpExitsZero) {
  const auto r = runApp("--help");
  EXPECT_EQ(r.status, 0);
  EXPECT_NE(r.output.find("usage: meshless-fem"), std::string::npos) << r.output;
}

TEST(Cli, MissingFileExitsOneNamingThePath) {
  const auto r = runApp("/nonexistent/scene.json --headless --backend cpu");
  EXPECT_EQ(r.status, 1) << r.output;
  EXPECT_NE(r.output.find("/nonexistent/scene.json"), std::string::npos) << r.output;
}

TEST(Cli, MeshErrorExitsOneWithFileAndLine) {
  const auto file = test::scratch("broken.tet");
  std::ofstream(file) << "tet 4 1\n0 0 0\n1 0 0\nzero 1 0\n0 0 1\n0 1 2 3\n";
  const auto r = runApp(file.string() + " --headless --backend cpu");
  EXPECT_EQ(r.status, 1) << r.output;
  EXPECT_NE(r.output.find(file.string() + ":4"), std::string::npos) << r.output;
}

TEST(Cli, BadOverrideExitsOneNamingTheKey) {
  const auto r = runApp(std::string(MFEM_DATA_DIR) + "/scenes/beam.json --headless --backend cpu --set material.nu=0.7");
  EXPECT_EQ(r.status, 1) << r.output;
  EXPECT_NE(r.output.find("material.nu"), std::string::npos) << r.output;
}

namespace {
// Largest |y - Y| over the beam's points after `frames` frames with the given E, via --export.
double beamSag(const std::string& E, int frames) {
  const auto out = test::scratch("beam_E" + E + ".tet");
  const std::string scene = std::string(MFEM_DATA_DIR) + "/scenes/beam.json";
  const auto r = runApp(scene + " --headless --backend cpu --frames " + std::to_string(frames) +
                        " --set material.E=" + E + " --set material.damping=20 --export " + out.string());
  EXPECT_EQ(r.status, 0) << r.output;
  const mesh::TetMesh rest = mesh::loadMesh(std::string(MFEM_DATA_DIR) + "/beam.tet");
  const mesh::TetMesh moved = mesh::loadMesh(out);
  double sag = 0;
  for (std::size_t i = 0; i < rest.position.size(); ++i)
    sag = std::max(sag, std::abs(moved.position[i].y - rest.position[i].y));
  return sag;
}
}  // namespace

TEST(Cli, ExportsTheRenderedMeshAndOnRequestTheSimulationPoints) {
  const auto rendered = test::scratch("liver_rendered.vtu"), points = test::scratch("liver_points.tet");
  const std::string scene = std::string(MFEM_DATA_DIR) + "/scenes/liver.json";
  const auto r = runApp(scene + " --headless --backend cpu --frames 3 --set simulation.points=600 --export " +
                        rendered.string() + " --export-simulation " + points.string());
  ASSERT_EQ(r.status, 0) << r.output;
  EXPECT_NE(r.output.find("simulated on "), std::string::npos) << r.output;
  const mesh::TetMesh rest = mesh::loadMesh(std::string(MFEM_DATA_DIR) + "/liver.tet");
  EXPECT_EQ(mesh::loadMesh(rendered).position.size(), rest.position.size());
  const mesh::TetMesh sim = mesh::loadMesh(points);
  EXPECT_NEAR(double(sim.position.size()), 600.0, 90.0);
  EXPECT_LT(sim.position.size(), rest.position.size());
}

TEST(Cli, StifferBeamDeflectsLess) {
  // Heavily damped so both have settled near their static sag after 2 s; static sag ~ 1/E.
  const double soft = beamSag("1e6", 120), stiff = beamSag("4e6", 120);
  EXPECT_GT(stiff, 0.0);
  EXPECT_LT(stiff, 0.5 * soft) << "soft " << soft << " m, stiff " << stiff << " m";
}

TEST(Cli, HeadlessCpuPrintsASummaryPerSimulatedSecond) {
  const auto r = runApp(std::string(MFEM_DATA_DIR) + "/scenes/beam.json --headless --backend cpu --frames 130");
  EXPECT_EQ(r.status, 0) << r.output;
  EXPECT_NE(r.output.find("t=1.00 s"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("t=2.00 s"), std::string::npos) << r.output;
  EXPECT_EQ(r.output.find("t=3.00 s"), std::string::npos) << r.output;
}

namespace {
std::string liverScene() { return std::string(MFEM_DATA_DIR) + "/scenes/liver.json"; }
bool mentionsNan(const std::string& text) {
  return text.find("nan") != std::string::npos || text.find("inf ") != std::string::npos;
}
}  // namespace

TEST(Cli, CpuWatchdogRestoresFailTheRunNamingTheFrame) {
  // 20 substeps where the CFL rule needs ~240: the explicit integrator blows up in the first frames,
  // and the CPU watchdog restores the state as the GPU one does.
  const auto r = runApp(liverScene() + " --headless --backend cpu --frames 70 --set substeps=20");
  EXPECT_EQ(r.status, 1) << r.output;
  EXPECT_NE(r.output.find("watchdog: restored the state ("), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("watchdog restored the state"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("first noticed at frame "), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("t=1.00 s"), std::string::npos) << "the summary is still printed: " << r.output;
  EXPECT_FALSE(mentionsNan(r.output)) << "the summary describes the restored state: " << r.output;
}

TEST(Cli, GpuWatchdogRestoresFailTheRunAndTheSummaryStaysFinite) {
  const auto r = runApp(liverScene() + " --headless --backend gpu --frames 60 --set substeps=20");
  EXPECT_EQ(r.status, 1) << r.output;
  EXPECT_NE(r.output.find("watchdog restored the state"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("non-finite position or velocity"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("t=1.00 s"), std::string::npos) << "the summary is still printed: " << r.output;
  EXPECT_FALSE(mentionsNan(r.output)) << "the summary describes the restored state: " << r.output;
}

TEST(Cli, StableRunExitsZeroWithoutWatchdogEvents) {
  const auto r = runApp(std::string(MFEM_DATA_DIR) + "/scenes/beam.json --headless --backend gpu --frames 60");
  EXPECT_EQ(r.status, 0) << r.output;
  EXPECT_EQ(r.output.find("watchdog"), std::string::npos) << r.output;
}

TEST(Cli, MaxSubstepsCapsTheFrameAndSaysSlowMotion) {
  const std::string beam = std::string(MFEM_DATA_DIR) + "/scenes/beam.json --headless --backend cpu --frames 60";
  const auto exact = runApp(beam);
  ASSERT_EQ(exact.status, 0) << exact.output;
  EXPECT_EQ(exact.output.find("slow motion"), std::string::npos) << "no cap unless asked: " << exact.output;
  const auto capped = runApp(beam + " --max-substeps 1");
  ASSERT_EQ(capped.status, 0) << capped.output;
  EXPECT_NE(capped.output.find("capped at 1 (--max-substeps): slow motion"), std::string::npos) << capped.output;
  EXPECT_NE(capped.output.find("substeps 1 "), std::string::npos) << capped.output;
  EXPECT_EQ(runApp(beam + " --max-substeps 0").status, 2);
}

TEST(Cli, WindowRunsAFewFramesUnderXvfb) {
  if (!test::onPath("xvfb-run")) GTEST_SKIP() << "xvfb-run not found";
  const auto shot = test::scratch("window.png");
  std::filesystem::remove(shot);
  const auto r = runApp(std::string(MFEM_DATA_DIR) + "/scenes/beam.json --frames 5 --size 800x600 --screenshot " +
                            shot.string(),
                        "xvfb-run -a -s '-screen 0 1024x768x24' ");
  ASSERT_EQ(r.status, 0) << r.output;
  const test::Image image = test::readPng(shot);
  EXPECT_EQ(image.width, 800);
  EXPECT_EQ(image.height, 600);
  constexpr double kMinDeviation = 5.0;  // panels and body on a flat background vary far more
  EXPECT_GT(test::greyDeviation(image), kMinDeviation);
}
