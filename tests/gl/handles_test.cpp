#include "gl/handles.h"
#include "gl_fixture.h"

#include <array>
#include <type_traits>

using mfem::gl::Buffer;

static_assert(!std::is_copy_constructible_v<Buffer>, "GL owners must not be copyable");
static_assert(std::is_nothrow_move_constructible_v<Buffer>);

class Handles : public mfem::test::GlTest {};

TEST_F(Handles, MoveZeroesTheSourceAndKeepsTheName) {
  const std::array<float, 4> data{1, 2, 3, 4};
  Buffer a(sizeof(data), data.data());
  const GLuint name = a.id();
  ASSERT_NE(name, 0u);
  Buffer b(std::move(a));
  EXPECT_EQ(a.id(), 0u);  // NOLINT(bugprone-use-after-move): the point of the test
  EXPECT_EQ(b.id(), name);
  EXPECT_TRUE(glIsBuffer(name));
}

TEST_F(Handles, DestructorDeletesTheName) {
  GLuint name = 0;
  {
    Buffer a(16, nullptr);
    name = a.id();
    EXPECT_TRUE(glIsBuffer(name));
  }
  EXPECT_FALSE(glIsBuffer(name));
}

TEST_F(Handles, MoveAssignmentReleasesTheOldName) {
  Buffer a(16, nullptr), b(16, nullptr);
  const GLuint old = b.id();
  b = std::move(a);
  EXPECT_FALSE(glIsBuffer(old));
  EXPECT_TRUE(glIsBuffer(b.id()));
}

TEST_F(Handles, QueryResultIsReadOnlyWhenAvailable) {
  mfem::gl::Query q(GL_TIME_ELAPSED);
  glBeginQuery(GL_TIME_ELAPSED, q.id());
  glEndQuery(GL_TIME_ELAPSED);
  glFinish();  // test only: force completion so availability is deterministic
  ASSERT_TRUE(q.available());
  EXPECT_GE(q.result(), 0u);
}
