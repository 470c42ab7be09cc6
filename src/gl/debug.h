#pragma once
// KHR_debug output (core since 4.3). Messages of high and medium severity (errors, undefined
// behaviour) are collected; tests assert that none arrived, the app prints them.
#include "gl/gl.h"

#include <string>
#include <vector>

namespace mfem::gl {

struct DebugLog {
  std::vector<std::string> errors;  // GL_DEBUG_TYPE_ERROR / UNDEFINED_BEHAVIOR / high severity
  bool echo = false;                // also print every collected message to stderr
};

// Installs a synchronous callback writing into `log` (which must outlive the context's use).
void enableDebugOutput(DebugLog& log);

// Driver description: "GL_VENDOR / GL_RENDERER / GL_VERSION".
std::string describeContext();

}  // namespace mfem::gl
