// Each C++ record of src/sim/gpu/records.h has the byte layout the driver gives its std430 block
// (shaders/common/pick_record.glsl, status_block.glsl): block size and every field's GL_OFFSET,
// queried from the linked programs that write them.
#include "sim/gpu/records.h"

#include "gl/shader.h"
#include "gl_fixture.h"

#include <cstddef>
#include <string>
#include <utility>
#include <vector>

using namespace mfem;
using sim::gpu::PickRecord;
using sim::gpu::StatusWords;

namespace {

class Records : public test::GlTest {};

GLint resourceProperty(GLuint program, GLenum interface, const std::string& name, GLenum property) {
  const GLuint index = glGetProgramResourceIndex(program, interface, name.c_str());
  if (index == GL_INVALID_INDEX) return -1;
  GLint value = -1;
  glGetProgramResourceiv(program, interface, index, 1, &property, 1, nullptr, &value);
  return value;
}

// The block's size and its variables' offsets (GL names) against the C++ struct's.
void expectLayout(const char* shader, const char* block, std::size_t size,
                  const std::vector<std::pair<std::string, std::size_t>>& offsets) {
  const gl::Program program = gl::buildProgram({{GL_COMPUTE_SHADER, shader}});
  EXPECT_EQ(resourceProperty(program.id(), GL_SHADER_STORAGE_BLOCK, block, GL_BUFFER_DATA_SIZE), GLint(size))
      << shader << ": " << block;
  for (const auto& [name, offset] : offsets)
    EXPECT_EQ(resourceProperty(program.id(), GL_BUFFER_VARIABLE, name, GL_OFFSET), GLint(offset))
        << shader << ": " << name << " (-1: not an active buffer variable)";
}

}  // namespace

TEST_F(Records, PickRecordMatchesTheStorageBlock) {
  expectLayout("sim/pick.comp", "PickBuffer", sizeof(PickRecord),
               {{"record.distanceBits", offsetof(PickRecord, distanceBits)},
                {"record.index", offsetof(PickRecord, index)},
                {"record.depth", offsetof(PickRecord, depth)},
                {"record.found", offsetof(PickRecord, found)},
                {"record.offset", offsetof(PickRecord, offset)},
                {"record.offsetSet", offsetof(PickRecord, offsetSet)},
                {"record.centre", offsetof(PickRecord, centre)},
                {"record.shown", offsetof(PickRecord, shown)}});
}

TEST_F(Records, StatusWordsMatchTheStorageBlock) {
  expectLayout("sim/watchdog.comp", "Status", sizeof(StatusWords),
               {{"status", offsetof(StatusWords, status)},
                {"stretchBits", offsetof(StatusWords, stretchBits)},
                {"inverted", offsetof(StatusWords, inverted)},
                {"simulatedFraction", offsetof(StatusWords, simulatedFraction)},
                {"stiffeningBits", offsetof(StatusWords, stiffeningBits)}});
}
