#pragma once
// GlTest: a gtest fixture giving each test the process's headless EGL context (created once,
// OpenGL 4.5 core, FBO bound) and failing the test when KHR_debug reported any GL error.
#include "gl/debug.h"
#include "gl/headless_context.h"

#include <gtest/gtest.h>

#include <memory>

namespace mfem::test {

struct GlEnvironment {
  std::unique_ptr<gl::HeadlessContext> context;
  gl::DebugLog log;
  static GlEnvironment& get() {
    static GlEnvironment env = [] {
      GlEnvironment e;
      e.context = std::make_unique<gl::HeadlessContext>(256, 256);
      return e;
    }();
    static bool debugOn = (gl::enableDebugOutput(env.log), true);
    (void)debugOn;
    return env;
  }
};

class GlTest : public ::testing::Test {
 protected:
  void SetUp() override {
    env_ = &GlEnvironment::get();
    env_->log.errors.clear();
    env_->context->bindFramebuffer();
  }
  void TearDown() override {
    glFinish();
    for (const std::string& e : env_->log.errors) ADD_FAILURE() << e;
  }
  gl::HeadlessContext& context() { return *env_->context; }
  gl::DebugLog& debugLog() { return env_->log; }

 private:
  GlEnvironment* env_ = nullptr;
};

}  // namespace mfem::test
