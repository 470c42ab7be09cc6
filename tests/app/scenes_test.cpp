// Every shipped scene (data/scenes/*.json) runs 120 frames headless through the real binary; its
// screenshot is not empty, and differs from the first frame's where the scene moves. Its default
// volume image shows the whole body with visible structure (the coverage measure of
// ../shared/tools/image_coverage.py, computed here).
#include "cli_support.h"
#include "sim/scene.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>

using namespace mfem;

namespace {

std::vector<std::string> shippedScenes() {
  std::vector<std::string> names;
  for (const auto& e : std::filesystem::directory_iterator(std::filesystem::path(MFEM_DATA_DIR) / "scenes"))
    if (e.path().extension() == ".json") names.push_back(e.path().stem().string());
  std::sort(names.begin(), names.end());
  return names;
}

class ShippedScene : public ::testing::TestWithParam<std::string> {};

struct Coverage {
  std::size_t footprint = 0;  // pixels of the body: the surface image differs from its background
  double shown = 0.0;         // fraction of the footprint where the volume image differs by >= 0.08
  double deviation = 0.0;     // standard deviation of the volume image's channels inside, 0..1
};

// Backgrounds are each image's pixel (2, 2); "differs" is the largest channel difference.
Coverage coverage(const test::Image& volume, const test::Image& surface) {
  const auto at = [](const test::Image& im, std::size_t p, int c) { return double(im.rgb[3 * p + std::size_t(c)]) / 255.0; };
  const std::size_t corner = std::size_t(2 * surface.width + 2), pixels = std::size_t(surface.width * surface.height);
  Coverage r;
  std::size_t shown = 0;
  double sum = 0.0, sum2 = 0.0;
  for (std::size_t p = 0; p < pixels; ++p) {
    double surfaceDiff = 0.0, volumeDiff = 0.0;
    for (int c = 0; c < 3; ++c) {
      surfaceDiff = std::max(surfaceDiff, std::abs(at(surface, p, c) - at(surface, corner, c)));
      volumeDiff = std::max(volumeDiff, std::abs(at(volume, p, c) - at(volume, corner, c)));
    }
    if (surfaceDiff <= 0.02) continue;
    ++r.footprint;
    shown += volumeDiff >= 0.08 ? 1 : 0;
    for (int c = 0; c < 3; ++c) sum += at(volume, p, c), sum2 += at(volume, p, c) * at(volume, p, c);
  }
  if (r.footprint == 0) return r;
  const double n = 3.0 * double(r.footprint), mean = sum / n;
  r.shown = double(shown) / double(r.footprint);
  r.deviation = std::sqrt(std::max(0.0, sum2 / n - mean * mean));
  return r;
}

}  // namespace

// The image-coverage measure (../shared/tools/image_coverage.py): 512 x 512 after 10 frames, the body's footprint from the same frame
// in --render surface.
TEST_P(ShippedScene, DefaultVolumeImageShowsTheWholeBody) {
  const std::filesystem::path scene = std::filesystem::path(MFEM_DATA_DIR) / "scenes" / (GetParam() + ".json");
  const sim::Scene parsed = sim::loadScene(scene);
  if (!std::filesystem::exists(parsed.mesh))
    GTEST_SKIP() << GetParam() << ": mesh " << parsed.mesh.string() << " not found (shared datasets absent)";
  const auto volume = test::scratch(GetParam() + "_volume.png"), surface = test::scratch(GetParam() + "_surface.png");
  const std::string common = scene.string() + " --headless --frames 10 --size 512x512 --screenshot ";
  const auto rv = test::runApp(common + volume.string());
  ASSERT_EQ(rv.status, 0) << rv.output;
  const auto rs = test::runApp(common + surface.string() + " --render surface");
  ASSERT_EQ(rs.status, 0) << rs.output;
  const Coverage c = coverage(test::readPng(volume), test::readPng(surface));
  EXPECT_GT(c.footprint, 5000u);
  EXPECT_GE(c.shown, 0.90) << "of " << c.footprint << " footprint pixels";
  EXPECT_GE(c.deviation, 0.05);
  std::printf("%s: footprint %zu px, volume image shows %.1f %%, deviation %.3f\n", GetParam().c_str(), c.footprint,
              100.0 * c.shown, c.deviation);
}

TEST_P(ShippedScene, Runs120FramesAndRendersTheBody) {
  const std::filesystem::path scene = std::filesystem::path(MFEM_DATA_DIR) / "scenes" / (GetParam() + ".json");
  const sim::Scene parsed = sim::loadScene(scene);
  if (!std::filesystem::exists(parsed.mesh))
    GTEST_SKIP() << GetParam() << ": mesh " << parsed.mesh.string() << " not found (shared datasets absent)";
  const auto first = test::scratch(GetParam() + "_1.png"), last = test::scratch(GetParam() + "_120.png");
  const std::string common = scene.string() + " --headless --size 320x240 --screenshot ";
  const auto r1 = test::runApp(common + first.string() + " --frames 1");
  ASSERT_EQ(r1.status, 0) << r1.output;
  const auto r = test::runApp(common + last.string() + " --frames 120");
  ASSERT_EQ(r.status, 0) << r.output;
  EXPECT_NE(r.output.find("t=2.00 s"), std::string::npos) << r.output;

  const test::Image a = test::readPng(first), b = test::readPng(last);
  ASSERT_EQ(b.width, 320);
  ASSERT_EQ(b.height, 240);
  // Grey-level spread: exactly 0 for the flat background alone; the faintest shipped body (the
  // raptor, thin parts nearly transparent in the default volume mode) measures ~2.2.
  constexpr double kMinDeviation = 1.0;
  EXPECT_GT(test::greyDeviation(b), kMinDeviation);
  const bool moves = glm::length(parsed.settings.gravity) > 0.0;
  constexpr double kMinChange = 0.05;  // mean byte change a visibly moved body causes; identical = 0
  if (moves) {
    EXPECT_GT(test::meanDifference(a, b), kMinChange) << "the scene should have moved";
  }
}

INSTANTIATE_TEST_SUITE_P(DataScenes, ShippedScene, ::testing::ValuesIn(shippedScenes()),
                         [](const auto& info) {
                           std::string name = info.param;
                           std::replace(name.begin(), name.end(), '-', '_');
                           return name;
                         });
