#include "app/options.h"

#include <gtest/gtest.h>

#include <vector>

using namespace mfem::app;

namespace {
Options parse(std::vector<const char*> args) {
  args.insert(args.begin(), "meshless-fem");
  return parseOptions(int(args.size()), args.data());
}
}  // namespace

TEST(Options, DefaultsOpenTheDefaultSceneOnTheGpu) {
  const Options o = parse({});
  EXPECT_FALSE(o.file);
  EXPECT_FALSE(o.headless);
  EXPECT_EQ(o.backend, Backend::Gpu);
  EXPECT_FALSE(o.render.has_value());  // the scene's render.mode decides
  EXPECT_TRUE(o.vsync);
}

TEST(Options, ParsesEveryOption) {
  const Options o = parse({"scene.json", "--headless", "--frames", "30", "--backend=cpu", "--set", "material.E=2e6",
                           "--set=kernel=spiky", "--export", "a.vtu", "--export", "b.tet", "--render", "wireframe",
                           "--size", "640x480", "--screenshot", "s.png", "--vsync", "off", "--shader-dir", "sh",
                           "--data-dir", "d"});
  EXPECT_EQ(o.file->string(), "scene.json");
  EXPECT_TRUE(o.headless);
  EXPECT_EQ(*o.frames, 30);
  EXPECT_EQ(o.backend, Backend::Cpu);
  EXPECT_EQ(o.overrides, (std::vector<std::string>{"material.E=2e6", "kernel=spiky"}));
  ASSERT_EQ(o.exports.size(), 2u);
  EXPECT_EQ(o.render, RenderMode::Wireframe);
  EXPECT_EQ(o.width, 640);
  EXPECT_EQ(o.height, 480);
  EXPECT_EQ(o.screenshot->string(), "s.png");
  EXPECT_FALSE(o.vsync);
  EXPECT_EQ(o.shaderDir->string(), "sh");
  EXPECT_EQ(o.dataDir->string(), "d");
}

TEST(Options, RejectsUnknownOptionsAndBadValues) {
  for (std::vector<const char*> bad : std::vector<std::vector<const char*>>{
           {"--bogus"}, {"--frames", "0"}, {"--frames", "ten"}, {"--frames"}, {"--size", "10x"}, {"--size", "x10"},
           {"--backend", "vulkan"}, {"--render", "raytrace"}, {"--export", "a.obj"}, {"--screenshot", "a.jpg"},
           {"--vsync", "maybe"}, {"--set", "noequals"}, {"a.json", "b.json"}}) {
    EXPECT_THROW(parse(bad), UsageError) << bad[0];
  }
}

TEST(Options, ErrorNamesTheOption) {
  try {
    parse({"--frames", "-3"});
    FAIL() << "no UsageError";
  } catch (const UsageError& e) {
    EXPECT_NE(std::string(e.what()).find("--frames"), std::string::npos) << e.what();
  }
}

TEST(Options, HelpIsAFlagAndTheUsageListsEveryOption) {
  EXPECT_TRUE(parse({"--help"}).help);
  const std::string usage = usageText();
  for (const char* option : {"--headless", "--scene", "--frames", "--backend", "--set", "--export", "--render",
                             "--size", "--screenshot", "--vsync", "--shader-dir", "--data-dir", "--help"})
    EXPECT_NE(usage.find(option), std::string::npos) << option;
}
