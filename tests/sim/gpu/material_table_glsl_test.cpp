// The GLSL twin of the material table (src/sim/core/material_model.h): elasticity.glsl's kModel<Key>
// ids, which the passes' MFEM_MATERIAL_MODEL define and the clock's model uniform are compared with.
#include "gl/shader.h"
#include "sim/core/material_model.h"

#include <gtest/gtest.h>

#include <cctype>
#include <map>
#include <regex>
#include <string>

namespace mfem::sim {
namespace {

TEST(ShaderTable, GlslModelIdsMatch) {
  const std::string text = gl::expandIncludes("common/elasticity.glsl").text;
  std::map<std::string, int> ids;  // lower-cased kModel suffix -> id
  const std::regex id(R"(kModel(\w+)\s*=\s*(\d+))");
  for (auto it = std::sregex_iterator(text.begin(), text.end(), id); it != std::sregex_iterator(); ++it) {
    std::string key = (*it)[1];
    for (char& c : key) c = char(std::tolower(static_cast<unsigned char>(c)));
    ids[key] = std::stoi((*it)[2]);
  }
  ASSERT_EQ(ids.size(), materialModels().size()) << "one kModel<Key> constant per table row";
  for (const MaterialModelInfo& row : materialModels()) {
    ASSERT_TRUE(ids.count(row.key)) << "elasticity.glsl lacks kModel for " << row.key;
    EXPECT_EQ(ids[row.key], glslId(row.model)) << row.key;
  }
}

}  // namespace
}  // namespace mfem::sim
