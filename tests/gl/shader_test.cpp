#include "gl/shader.h"
#include "gl_fixture.h"

#include <vector>

using namespace mfem::gl;

TEST(ShaderLoader, IncludesAreSplicedWithLineDirectives) {
  const ExpandedSource s = expandIncludes("test/capture.vert");
  ASSERT_EQ(s.files.size(), 2u);
  EXPECT_NE(s.text.find("#line 1 1"), std::string::npos);
  EXPECT_NE(s.text.find("#line 1 2"), std::string::npos);
  EXPECT_NE(s.text.find("transformValue(vec4 v"), std::string::npos);
  EXPECT_NE(s.text.find("#line 3 1"), std::string::npos);  // back in the parent after line 2
}

TEST(ShaderLoader, IncludeCycleIsAnError) {
  try {
    expandIncludes("test/include_cycle/a.glsl");
    FAIL() << "cycle not detected";
  } catch (const ShaderError& e) {
    EXPECT_NE(std::string(e.what()).find("cycle"), std::string::npos) << e.what();
  }
}

TEST(ShaderLoader, MissingFileIsNamed) {
  try {
    expandIncludes("test/no_such_shader.vert");
    FAIL();
  } catch (const ShaderError& e) {
    EXPECT_NE(std::string(e.what()).find("no_such_shader.vert"), std::string::npos);
  }
}

TEST(ShaderLoader, MesaAndNvidiaLogsAreRewrittenToFileLine) {
  ExpandedSource s;
  s.files = {"a.vert", "common/b.glsl"};
  EXPECT_EQ(rewriteLog("2:42(7): error: bad", s), "common/b.glsl:42:7: error: bad\n");
  EXPECT_EQ(rewriteLog("1(3) : error C0000: x", s), "a.vert:3: error C0000: x\n");
}

class ShaderBuild : public mfem::test::GlTest {};

TEST_F(ShaderBuild, CompileErrorNamesTheIncludedFileAndLine) {
  try {
    buildProgram({{GL_VERTEX_SHADER, "test/broken.vert"}});
    FAIL() << "broken shader compiled";
  } catch (const ShaderError& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find("broken_include.glsl:4"), std::string::npos) << what;
  }
  debugLog().errors.clear();  // the failed compile may be reported through KHR_debug as well
}
