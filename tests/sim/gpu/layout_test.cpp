// shaders/common/layout.glsl and src/sim/gpu/layout.h define the same numbers; and the linked
// programs really use them (attribute locations and sampler units queried from GL).
#include "sim/gpu/layout.h"

#include "gl/shader.h"
#include "gl_fixture.h"

#include <cstdint>
#include <fstream>
#include <map>
#include <regex>
#include <sstream>
#include <string>

namespace layout = mfem::sim::gpu::layout;

namespace {

std::map<std::string, std::uint64_t> parseDefines(const std::filesystem::path& file) {
  std::ifstream in(file);
  std::map<std::string, std::uint64_t> defines;
  const std::regex define(R"(^\s*#define\s+(MFEM_\w+)\s+(0x[0-9A-Fa-f]+|\d+)u?\b)");
  std::string line;
  std::smatch m;
  while (std::getline(in, line))
    if (std::regex_search(line, m, define)) defines[m[1]] = std::stoull(m[2], nullptr, 0);
  return defines;
}

}  // namespace

TEST(Layout, GlslDefinesMatchTheConstexprs) {
  const auto defines = parseDefines(mfem::gl::shaderDir() / "common/layout.glsl");
  const std::map<std::string, std::uint64_t> expected = {
      {"MFEM_LOC_POSITION", layout::kLocPosition},
      {"MFEM_LOC_VELOCITY", layout::kLocVelocity},
      {"MFEM_UNIT_POSITION", layout::kUnitPosition},
      {"MFEM_UNIT_NEIGHBOURS", layout::kUnitNeighbours},
      {"MFEM_UNIT_NEIGHBOUR_OFFSET", layout::kUnitNeighbourOffset},
      {"MFEM_UNIT_REVERSE", layout::kUnitReverse},
      {"MFEM_UNIT_REVERSE_OFFSET", layout::kUnitReverseOffset},
      {"MFEM_UNIT_POINT_A", layout::kUnitPointA},
      {"MFEM_UNIT_POINT_B", layout::kUnitPointB},
      {"MFEM_UNIT_POINT_C", layout::kUnitPointC},
      {"MFEM_UNIT_FORCE_MATRIX", layout::kUnitForceMatrix},
      {"MFEM_UNIT_PICK", layout::kUnitPick},
      {"MFEM_UNIT_VELOCITY", layout::kUnitVelocity},
      {"MFEM_SSBO_PICK", layout::kSsboPick},
      {"MFEM_SSBO_STATUS", layout::kSsboStatus},
      {"MFEM_STATUS_NONFINITE", layout::kStatusNonFinite},
      {"MFEM_STATUS_TOO_FAST", layout::kStatusTooFast},
      {"MFEM_PICK_NONE", layout::kPickNone},
      {"MFEM_COMPUTE_GROUP", layout::kComputeGroup},
  };
  EXPECT_EQ(defines.size(), expected.size()) << "layout.glsl and layout.h list different names";
  for (const auto& [name, value] : expected) {
    const auto it = defines.find(name);
    ASSERT_NE(it, defines.end()) << name << " missing from layout.glsl";
    EXPECT_EQ(it->second, value) << name;
  }
}

class LayoutGl : public mfem::test::GlTest {};

// Each sampler of `program` is bound to its layout unit.
void expectUnits(const mfem::gl::Program& program, const std::map<std::string, int>& units) {
  for (const auto& [name, unit] : units) {
    const GLint location = program.uniform(name.c_str());
    ASSERT_NE(location, -1) << name;
    GLint bound = -1;
    glGetUniformiv(program.id(), location, &bound);
    EXPECT_EQ(bound, unit) << name;
  }
}

TEST_F(LayoutGl, LinkedProgramsUseTheLocationsAndUnits) {
  const mfem::gl::Program force = mfem::gl::buildProgram({{GL_VERTEX_SHADER, "sim/force.vert"}},
                                                         {{"MFEM_DRAG"}, {"MFEM_FIXED"}},
                                                         {"outPosition", "outVelocity"});
  EXPECT_EQ(glGetAttribLocation(force.id(), "position"), layout::kLocPosition);
  EXPECT_EQ(glGetAttribLocation(force.id(), "velocity"), layout::kLocVelocity);
  const std::map<std::string, int> units = {{"forceMatrices", layout::kUnitForceMatrix},
                                            {"reverseNeighbours", layout::kUnitReverse},
                                            {"reverseOffset", layout::kUnitReverseOffset},
                                            {"pointA", layout::kUnitPointA},
                                            {"pointB", layout::kUnitPointB},
                                            {"pointC", layout::kUnitPointC},
                                            {"pick", layout::kUnitPick}};
  expectUnits(force, units);
  const mfem::gl::Program centroid =
      mfem::gl::buildProgram({{GL_COMPUTE_SHADER, "sim/drag_centroid.comp"}}, {{"MFEM_KERNEL_NORMAL"}});
  const std::map<std::string, int> centroidUnits = {{"positions", layout::kUnitPosition},
                                                    {"neighbours", layout::kUnitNeighbours},
                                                    {"neighbourOffset", layout::kUnitNeighbourOffset},
                                                    {"pointB", layout::kUnitPointB},
                                                    {"pointC", layout::kUnitPointC}};
  expectUnits(centroid, centroidUnits);
  const mfem::gl::Program strain = mfem::gl::buildProgram({{GL_VERTEX_SHADER, "sim/strain.vert"}}, {},
                                                          {"g0", "g1", "g2"}, GL_INTERLEAVED_ATTRIBS);
  EXPECT_EQ(glGetAttribLocation(strain.id(), "position"), layout::kLocPosition);
  GLint bound = -1;
  glGetUniformiv(strain.id(), strain.uniform("neighbours"), &bound);
  EXPECT_EQ(bound, layout::kUnitNeighbours);
}
