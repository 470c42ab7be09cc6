// shaders/render/render_units.glsl and src/render/renderer_gpu.h define the same texture units and
// bindings, and the linked render programs really use them (sampler units queried from GL).
#include "render/renderer.h"
#include "render/renderer_gpu.h"

#include "gl/shader.h"
#include "gl_fixture.h"
#include "layout_check.h"

#include <map>
#include <string>

namespace unit = mfem::render::unit;

TEST(RenderLayout, GlslDefinesMatchTheConstexprs) {
  mfem::test::expectDefines(mfem::gl::shaderDir() / "render/render_units.glsl",
                            {{"MFEM_RENDER_UNIT_POSITION", unit::kPosition},
                             {"MFEM_RENDER_UNIT_SCALAR", unit::kScalar},
                             {"MFEM_RENDER_UNIT_TETS", unit::kTets},
                             {"MFEM_RENDER_UNIT_TRANSFER", unit::kTransfer},
                             {"MFEM_RENDER_UNIT_HAPT_TABLE", unit::kHaptTable},
                             {"MFEM_RENDER_UNIT_DISTANCE", unit::kDistance},
                             {"MFEM_RENDER_UNIT_PICK", unit::kPick},
                             {"MFEM_RENDER_SSBO_KEYS", mfem::render::kKeysBinding},
                             {"MFEM_RENDER_SSBO_RANGE", mfem::render::kRangeBinding},
                             {"MFEM_RENDER_UBO_RANGE", mfem::render::kRangeUniformBlock}});
}

class RenderLayoutGl : public mfem::test::GlTest {};

TEST_F(RenderLayoutGl, LinkedProgramsUseTheUnits) {
  const mfem::gl::Program hapt = mfem::gl::buildProgram({{GL_VERTEX_SHADER, "render/hapt.vert"},
                                                         {GL_GEOMETRY_SHADER, "render/hapt.geom"},
                                                         {GL_FRAGMENT_SHADER, "render/hapt.frag"}});
  mfem::test::expectUnits(hapt, {{"position", int(unit::kPosition)},
                                 {"scalar", int(unit::kScalar)},
                                 {"tets", int(unit::kTets)},
                                 {"haptTable", int(unit::kHaptTable)}});
  const mfem::gl::Program surface = mfem::gl::buildProgram(
      {{GL_VERTEX_SHADER, "render/inspect.vert"}, {GL_FRAGMENT_SHADER, "render/inspect.frag"}}, {{"MFEM_SHADE_SURFACE"}});
  mfem::test::expectUnits(surface, {{"position", int(unit::kPosition)}, {"transfer", int(unit::kTransfer)}});
  const mfem::gl::Program keys = mfem::gl::buildProgram({{GL_COMPUTE_SHADER, "render/depth_keys.comp"}});
  mfem::test::expectUnits(keys, {{"position", int(unit::kPosition)}, {"tets", int(unit::kTets)}});
  const GLuint block = glGetProgramResourceIndex(keys.id(), GL_SHADER_STORAGE_BLOCK, "Keys");
  ASSERT_NE(block, GL_INVALID_INDEX);
  const GLenum property = GL_BUFFER_BINDING;
  GLint binding = -1;
  glGetProgramResourceiv(keys.id(), GL_SHADER_STORAGE_BLOCK, block, 1, &property, 1, nullptr, &binding);
  EXPECT_EQ(binding, GLint(mfem::render::kKeysBinding));
}
