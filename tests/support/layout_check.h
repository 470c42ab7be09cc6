#pragma once
// Helpers of the layout agreement tests (tests/sim/gpu/layout_test.cpp,
// tests/render/render_layout_test.cpp): a GLSL file's numeric #defines, and the units a linked
// program's samplers are bound to.
#include "gl/shader.h"

#include <gtest/gtest.h>

#include <cstdint>
#include <filesystem>
#include <fstream>
#include <map>
#include <regex>
#include <string>

namespace mfem::test {

// Every `#define MFEM_NAME number` (decimal or hex, optional u suffix) of the file.
inline std::map<std::string, std::uint64_t> parseDefines(const std::filesystem::path& file) {
  std::ifstream in(file);
  std::map<std::string, std::uint64_t> defines;
  const std::regex define(R"(^\s*#define\s+(MFEM_\w+)\s+(0x[0-9A-Fa-f]+|\d+)u?\b)");
  std::string line;
  std::smatch m;
  while (std::getline(in, line))
    if (std::regex_search(line, m, define)) defines[m[1]] = std::stoull(m[2], nullptr, 0);
  return defines;
}

// The file defines exactly the names of `expected`, with those values.
inline void expectDefines(const std::filesystem::path& file, const std::map<std::string, std::uint64_t>& expected) {
  const auto defines = parseDefines(file);
  EXPECT_EQ(defines.size(), expected.size()) << file << " and its C++ mirror list different names";
  for (const auto& [name, value] : expected) {
    const auto it = defines.find(name);
    ASSERT_NE(it, defines.end()) << name << " missing from " << file;
    EXPECT_EQ(it->second, value) << name;
  }
}

// Each sampler of `program` is bound to its unit (queried from the linked program).
inline void expectUnits(const gl::Program& program, const std::map<std::string, int>& units) {
  for (const auto& [name, unit] : units) {
    const GLint location = program.uniform(name.c_str());
    ASSERT_NE(location, -1) << name;
    GLint bound = -1;
    glGetUniformiv(program.id(), location, &bound);
    EXPECT_EQ(bound, unit) << name;
  }
}

}  // namespace mfem::test
