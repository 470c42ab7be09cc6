#include "gl/debug.h"

#include <cstdio>

namespace mfem::gl {
namespace {

void GLAPIENTRY onMessage(GLenum /*source*/, GLenum type, GLuint id, GLenum severity,
                          GLsizei length, const GLchar* message, const void* user) {
  auto* log = static_cast<DebugLog*>(const_cast<void*>(user));
  const bool serious = type == GL_DEBUG_TYPE_ERROR || type == GL_DEBUG_TYPE_UNDEFINED_BEHAVIOR ||
                       severity == GL_DEBUG_SEVERITY_HIGH;
  if (!serious) return;
  std::string text = "GL error " + std::to_string(id) + ": " + std::string(message, std::size_t(length));
  if (log->echo) std::fprintf(stderr, "%s\n", text.c_str());
  log->errors.push_back(std::move(text));
}

}  // namespace

void enableDebugOutput(DebugLog& log) {
  glEnable(GL_DEBUG_OUTPUT);
  glEnable(GL_DEBUG_OUTPUT_SYNCHRONOUS);
  glDebugMessageCallback(onMessage, &log);
  glDebugMessageControl(GL_DONT_CARE, GL_DONT_CARE, GL_DONT_CARE, 0, nullptr, GL_TRUE);
}

std::string describeContext() {
  auto str = [](GLenum name) {
    const GLubyte* s = glGetString(name);
    return s ? std::string(reinterpret_cast<const char*>(s)) : std::string("?");
  };
  return str(GL_VENDOR) + " / " + str(GL_RENDERER) + " / " + str(GL_VERSION);
}

}  // namespace mfem::gl
