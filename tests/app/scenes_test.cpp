// Every shipped scene (data/scenes/*.json) runs 120 frames headless through the real binary; its
// screenshot is not empty, and differs from the first frame's where the scene moves.
#include "cli_support.h"
#include "sim/scene.h"

#include <gtest/gtest.h>

#include <algorithm>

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

}  // namespace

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
