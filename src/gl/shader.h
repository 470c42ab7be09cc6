#pragma once
// Shader programs from files under shaders/.
//
// The loader expands `#include "relative/path.glsl"` recursively (paths relative to the including
// file, then to the shader root; a cycle is an error), writes `#line L N` at each splice so the
// driver reports positions in the original files, and passes the sources to glShaderSource as
// separate strings: {"#version 450 core\n", defines prologue, expanded body}. Compile and link logs
// are rewritten from the driver's "N:L(C)" (Mesa) or "N(L)" (NVIDIA) to "path:L:C:" and thrown.
#include "gl/handles.h"

#include <filesystem>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

namespace mfem::gl {

class ShaderError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// The shader root: $MFEM_SHADER_DIR if set, else the compile-time MFEM_SHADER_DIR (source tree).
std::filesystem::path shaderDir();
void setShaderDir(const std::filesystem::path& dir);  // command-line override

struct Define {
  std::string name;
  std::string value = "1";
};

struct ShaderStage {
  GLenum type;                  // GL_VERTEX_SHADER, GL_GEOMETRY_SHADER, ...
  std::filesystem::path file;   // relative to shaderDir(), or absolute
};

struct ExpandedSource {
  std::string text;                             // body with #line directives
  std::vector<std::filesystem::path> files;     // source-string number N -> file (N >= 1)
};

// Expands includes of `file` (throws ShaderError naming the including file:line on a missing file
// or a cycle).
ExpandedSource expandIncludes(const std::filesystem::path& file);

// Rewrites a driver info log with the file table of `source` ("N:L(C): msg" -> "path:L:C: msg").
std::string rewriteLog(const std::string& log, const ExpandedSource& source);

// Compiles and links the stages. `feedbackVaryings`, when non-empty, are captured with
// GL_INTERLEAVED_ATTRIBS or GL_SEPARATE_ATTRIBS (`feedbackMode`). Throws ShaderError.
Program buildProgram(const std::vector<ShaderStage>& stages, const std::vector<Define>& defines = {},
                     const std::vector<std::string>& feedbackVaryings = {},
                     GLenum feedbackMode = GL_SEPARATE_ATTRIBS);

}  // namespace mfem::gl
