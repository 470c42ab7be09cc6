// Tests src/render/transfer_function.cpp: control points, presets, .tf loading and its errors.
#include "render/transfer_function.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

using namespace mfem::render;

namespace {

std::filesystem::path writeTemp(const std::string& name, const std::string& text) {
  const auto path = std::filesystem::temp_directory_path() / ("mfem_render_" + name);
  std::ofstream(path) << text;
  return path;
}

std::string rows(int n, const char* row = "0.5 0.25 1 0.125") {
  std::string s;
  for (int i = 0; i < n; ++i) s += std::string(row) + "\n";
  return s;
}

std::string errorOf(const std::filesystem::path& file) {
  try {
    loadTransferFunction(file);
  } catch (const TransferFunctionError& e) {
    return e.what();
  }
  return "no error";
}

}  // namespace

TEST(TransferFunction, ControlPointsInterpolateLinearlyAndClamp) {
  constexpr float kTolerance = 1e-6f;  // float arithmetic on values in [0, 1]
  const TransferFunction tf = TransferFunction::fromControlPoints(
      {{0.75f, {1, 0, 0, 1}}, {0.25f, {0, 0, 1, 0}}});  // unsorted on purpose
  EXPECT_NEAR(tf.sample(0.0f).b, 1.0f, kTolerance);       // clamped below the first point
  EXPECT_NEAR(tf.sample(1.0f).r, 1.0f, kTolerance);       // clamped above the last
  EXPECT_NEAR(tf.sample(0.5f).a, 0.5f, 1.0f / 255.0f);    // half way, up to one table step
  EXPECT_NEAR(tf.sample(2.0f).a, tf.sample(1.0f).a, kTolerance);
  EXPECT_THROW(TransferFunction::fromControlPoints({}), std::invalid_argument);
  EXPECT_THROW(TransferFunction::fromControlPoints({{1.5f, {0, 0, 0, 0}}}), std::invalid_argument);
}

TEST(TransferFunction, SampleMatchesLinearTextureFiltering) {
  TransferFunction tf;
  for (int i = 0; i < TransferFunction::kSize; ++i) tf.table[std::size_t(i)] = glm::vec4(float(i % 2));
  EXPECT_FLOAT_EQ(tf.sample(1.0f / 255.0f).r, 1.0f);       // texel centre 1
  EXPECT_FLOAT_EQ(tf.sample(1.5f / 255.0f).r, 0.5f);       // half way between centres 1 and 2
}

TEST(TransferFunction, PresetsDiffer) {
  EXPECT_NE(preset(TransferPreset::Tissue).sample(0.5f), preset(TransferPreset::Rainbow).sample(0.5f));
  EXPECT_NE(preset(TransferPreset::Grayscale).sample(0.5f), preset(TransferPreset::Rainbow).sample(0.5f));
  EXPECT_STREQ(presetName(TransferPreset::Grayscale), "grayscale");
}

TEST(TransferFunction, LoadsHaptTfFile) {
  const auto file = writeTemp("ok.tf", "# comment\n256\n" + rows(255) + "1 1 1 1\n");
  const TransferFunction tf = loadTransferFunction(file);
  EXPECT_FLOAT_EQ(tf.table[0].g, 0.25f);
  EXPECT_FLOAT_EQ(tf.table[255].a, 1.0f);
}

TEST(TransferFunction, TfErrorsNameFileAndLine) {
  const auto wrongCount = writeTemp("count.tf", "128\n" + rows(128));
  EXPECT_NE(errorOf(wrongCount).find("count.tf:1: expected the count 256"), std::string::npos) << errorOf(wrongCount);
  const auto shortFile = writeTemp("short.tf", "256\n" + rows(10));
  EXPECT_NE(errorOf(shortFile).find("short.tf:11: expected 256 rows"), std::string::npos) << errorOf(shortFile);
  const auto badNumber = writeTemp("bad.tf", "256\n" + rows(3) + "0.1 x 0.2 0.3\n" + rows(252));
  EXPECT_NE(errorOf(badNumber).find("bad.tf:5: expected four numbers"), std::string::npos) << errorOf(badNumber);
  const auto outOfRange = writeTemp("range.tf", "256\n" + rows(7) + "0.1 2 0.2 0.3\n" + rows(248));
  EXPECT_NE(errorOf(outOfRange).find("range.tf:9: value"), std::string::npos) << errorOf(outOfRange);
  const auto tooMany = writeTemp("many.tf", "256\n" + rows(257));
  EXPECT_NE(errorOf(tooMany).find("many.tf:258: more than 256"), std::string::npos) << errorOf(tooMany);
  EXPECT_NE(errorOf("/nonexistent/x.tf").find("x.tf:0: cannot open"), std::string::npos);
}
