#include "gl/shader.h"

#include <cstdlib>
#include <fstream>
#include <regex>
#include <sstream>

namespace mfem::gl {
namespace fs = std::filesystem;

namespace {

fs::path& shaderDirOverride() {
  static fs::path dir;
  return dir;
}

std::string readFile(const fs::path& file) {
  std::ifstream in(file, std::ios::binary);
  if (!in) throw ShaderError(file.string() + ": cannot open shader file");
  std::ostringstream text;
  text << in.rdbuf();
  return text.str();
}

fs::path resolve(const fs::path& file, const fs::path& from) {
  if (file.is_absolute()) return file;
  if (!from.empty() && fs::exists(from.parent_path() / file)) return from.parent_path() / file;
  return shaderDir() / file;
}

// Matches `#include "x"` with optional spaces; returns the quoted path or empty.
std::string includeTarget(const std::string& line) {
  static const std::regex pattern(R"(^\s*#\s*include\s+"([^"]+)\"\s*$)");
  std::smatch m;
  return std::regex_match(line, m, pattern) ? m[1].str() : std::string();
}

void expandInto(const fs::path& file, ExpandedSource& out, std::vector<fs::path>& stack) {
  for (const fs::path& open : stack)
    if (fs::equivalent(open, file))
      throw ShaderError(stack.back().string() + ": #include cycle through " + file.string());
  stack.push_back(file);
  out.files.push_back(file);
  const std::size_t id = out.files.size();
  const std::string text = readFile(file);
  out.text += "#line 1 " + std::to_string(id) + "\n";
  std::istringstream lines(text);
  std::string line;
  for (int number = 1; std::getline(lines, line); ++number) {
    const std::string target = includeTarget(line);
    if (target.empty()) {
      out.text += line + "\n";
      continue;
    }
    const fs::path included = resolve(target, file);
    if (!fs::exists(included))
      throw ShaderError(file.string() + ":" + std::to_string(number) + ": #include \"" + target +
                        "\" not found");
    expandInto(included, out, stack);
    out.text += "#line " + std::to_string(number + 1) + " " + std::to_string(id) + "\n";
  }
  stack.pop_back();
}

// Info log of a shader or program (getIv/getLog: glGetShaderiv/InfoLog or glGetProgramiv/InfoLog).
template <class GetIv, class GetLog>
std::string infoLog(GLuint name, GetIv getIv, GetLog getLog) {
  GLint length = 0;
  getIv(name, GL_INFO_LOG_LENGTH, &length);
  std::string log(std::size_t(length > 0 ? length : 0), '\0');
  if (length > 0) getLog(name, length, nullptr, log.data());
  while (!log.empty() && (log.back() == '\0' || log.back() == '\n')) log.pop_back();
  return log;
}

std::string shaderLog(GLuint shader) { return infoLog(shader, glGetShaderiv, glGetShaderInfoLog); }
std::string programLog(GLuint program) { return infoLog(program, glGetProgramiv, glGetProgramInfoLog); }

std::string definesPrologue(const std::vector<Define>& defines) {
  std::string text;
  for (const Define& d : defines) text += "#define " + d.name + " " + d.value + "\n";
  return text;
}

}  // namespace

fs::path shaderDir() {
  if (!shaderDirOverride().empty()) return shaderDirOverride();
  if (const char* env = std::getenv("MFEM_SHADER_DIR"); env && *env) return env;
  return MFEM_SHADER_DIR;
}

void setShaderDir(const fs::path& dir) { shaderDirOverride() = dir; }

ExpandedSource expandIncludes(const fs::path& file) {
  ExpandedSource out;
  std::vector<fs::path> stack;
  const fs::path path = resolve(file, {});
  if (!fs::exists(path)) throw ShaderError(path.string() + ": shader file not found");
  expandInto(path, out, stack);
  return out;
}

std::string rewriteLog(const std::string& log, const ExpandedSource& source) {
  // Mesa: "3:42(7): error: ..."; NVIDIA: "3(42) : error ...".
  static const std::regex mesa(R"(^(\d+):(\d+)\((\d+)\):\s*(.*)$)");
  static const std::regex nvidia(R"(^(\d+)\((\d+)\)\s*:\s*(.*)$)");
  auto fileOf = [&](const std::string& n) {
    const std::size_t id = std::stoul(n);
    return id >= 1 && id <= source.files.size() ? source.files[id - 1].string()
                                                : "<prologue " + n + ">";
  };
  std::istringstream lines(log);
  std::string line, out;
  std::smatch m;
  while (std::getline(lines, line)) {
    if (std::regex_match(line, m, mesa))
      out += fileOf(m[1]) + ":" + m[2].str() + ":" + m[3].str() + ": " + m[4].str() + "\n";
    else if (std::regex_match(line, m, nvidia))
      out += fileOf(m[1]) + ":" + m[2].str() + ": " + m[3].str() + "\n";
    else
      out += line + "\n";
  }
  return out;
}

Program buildProgram(const std::vector<ShaderStage>& stages, const std::vector<Define>& defines,
                     const std::vector<std::string>& feedbackVaryings, GLenum feedbackMode) {
  Program program(glCreateProgram());
  const std::string prologue = definesPrologue(defines);
  std::vector<GLuint> shaders;
  auto cleanup = [&] {
    for (GLuint s : shaders) glDeleteShader(s);
  };
  for (const ShaderStage& stage : stages) {
    ExpandedSource source;
    try {
      source = expandIncludes(stage.file);
    } catch (...) {
      cleanup();
      throw;
    }
    const char* strings[] = {"#version 450 core\n", prologue.c_str(), source.text.c_str()};
    const GLuint shader = glCreateShader(stage.type);
    shaders.push_back(shader);
    glShaderSource(shader, 3, strings, nullptr);
    glCompileShader(shader);
    GLint ok = GL_FALSE;
    glGetShaderiv(shader, GL_COMPILE_STATUS, &ok);
    if (ok != GL_TRUE) {
      const std::string log = rewriteLog(shaderLog(shader), source);
      cleanup();
      throw ShaderError("shader compile failed: " + resolve(stage.file, {}).string() + "\n" + log);
    }
    glAttachShader(program.id(), shader);
  }
  if (!feedbackVaryings.empty()) {
    std::vector<const char*> names;
    for (const std::string& v : feedbackVaryings) names.push_back(v.c_str());
    glTransformFeedbackVaryings(program.id(), GLsizei(names.size()), names.data(), feedbackMode);
  }
  glLinkProgram(program.id());
  cleanup();
  GLint linked = GL_FALSE;
  glGetProgramiv(program.id(), GL_LINK_STATUS, &linked);
  if (linked != GL_TRUE) {
    std::string files;
    for (const ShaderStage& s : stages) files += " " + s.file.string();
    throw ShaderError("program link failed:" + files + "\n" + programLog(program.id()));
  }
  return program;
}

}  // namespace mfem::gl
