#include "gl/shader.h"
#include "gl_fixture.h"

#include <vector>

using namespace mfem::gl;

class TransformFeedbackHarness : public mfem::test::GlTest {};

TEST_F(TransformFeedbackHarness, CapturesWhatTheVertexShaderWrites) {
  constexpr int kCount = 1000;
  std::vector<float> input(4 * kCount);
  for (int i = 0; i < 4 * kCount; ++i) input[std::size_t(i)] = 0.25f * float(i % 97);
  Buffer in(GLsizeiptr(input.size() * sizeof(float)), input.data());
  std::vector<float> poison(input.size(), -12345.0f);
  Buffer out(GLsizeiptr(poison.size() * sizeof(float)), poison.data());

  Program program = buildProgram({{GL_VERTEX_SHADER, "test/capture.vert"}}, {}, {"captured"});
  VertexArray vao = VertexArray::create();
  glVertexArrayVertexBuffer(vao.id(), 0, in.id(), 0, 4 * sizeof(float));
  glEnableVertexArrayAttrib(vao.id(), 0);
  glVertexArrayAttribFormat(vao.id(), 0, 4, GL_FLOAT, GL_FALSE, 0);
  glVertexArrayAttribBinding(vao.id(), 0, 0);
  TransformFeedback tf = TransformFeedback::create();
  glTransformFeedbackBufferBase(tf.id(), 0, out.id());

  glUseProgram(program.id());
  glUniform1f(program.uniform("scale"), 2.0f);
  glBindVertexArray(vao.id());
  glBindTransformFeedback(GL_TRANSFORM_FEEDBACK, tf.id());
  glEnable(GL_RASTERIZER_DISCARD);
  glBeginTransformFeedback(GL_POINTS);
  glDrawArrays(GL_POINTS, 0, kCount);
  glEndTransformFeedback();
  glDisable(GL_RASTERIZER_DISCARD);
  glBindTransformFeedback(GL_TRANSFORM_FEEDBACK, 0);

  std::vector<float> result(input.size());
  glGetNamedBufferSubData(out.id(), 0, GLsizeiptr(result.size() * sizeof(float)), result.data());
  for (int i = 0; i < kCount; ++i)
    for (int c = 0; c < 4; ++c) {
      const std::size_t k = std::size_t(4 * i + c);
      ASSERT_FLOAT_EQ(result[k], input[k] * 2.0f + float(i)) << "vertex " << i << " component " << c;
    }
}
