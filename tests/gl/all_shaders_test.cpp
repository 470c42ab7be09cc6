// Every shader file under shaders/ compiles on this driver (llvmpipe in CI), so a typo in any pass
// fails the suite even before that pass has a test of its own. Files under shaders/test/ that are
// broken on purpose are skipped. Linking is covered by each pass's own tests.
#include "gl/shader.h"
#include "gl_fixture.h"

#include <filesystem>
#include <map>

namespace fs = std::filesystem;

class AllShaders : public mfem::test::GlTest {};

TEST_F(AllShaders, EveryStageFileCompiles) {
  const std::map<std::string, GLenum> stages = {{".vert", GL_VERTEX_SHADER},
                                                {".geom", GL_GEOMETRY_SHADER},
                                                {".frag", GL_FRAGMENT_SHADER},
                                                {".comp", GL_COMPUTE_SHADER}};
  int compiled = 0;
  for (const auto& entry : fs::recursive_directory_iterator(mfem::gl::shaderDir())) {
    const auto stage = stages.find(entry.path().extension().string());
    if (stage == stages.end() || entry.path().filename().string().starts_with("broken")) continue;
    const mfem::gl::ExpandedSource source = mfem::gl::expandIncludes(entry.path());
    const char* strings[] = {"#version 450 core\n", source.text.c_str()};
    const GLuint shader = glCreateShader(stage->second);
    glShaderSource(shader, 2, strings, nullptr);
    glCompileShader(shader);
    GLint ok = GL_FALSE;
    glGetShaderiv(shader, GL_COMPILE_STATUS, &ok);
    if (ok != GL_TRUE) {
      char log[4096] = {};
      glGetShaderInfoLog(shader, sizeof(log), nullptr, log);
      ADD_FAILURE() << entry.path() << ":\n" << mfem::gl::rewriteLog(log, source);
    }
    glDeleteShader(shader);
    ++compiled;
  }
  EXPECT_GT(compiled, 0);
}
