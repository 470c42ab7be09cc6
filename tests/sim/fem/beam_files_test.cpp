// Tests src/sim/fem/beam_files.cpp: .fix0 / .tip readers, good and bad input.
#include "sim/fem/beam_files.h"

#include "datasets.h"
#include "mesh/tet_mesh.h"

#include <gtest/gtest.h>

#include <unistd.h>

#include <fstream>
#include <functional>
#include <string>

namespace mfem::fem {
namespace {

// A file under the test's temporary directory, removed on destruction.
class TempFile {
 public:
  TempFile(const std::string& name, const std::string& text)
      : path_(std::filesystem::temp_directory_path() / ("mfem_fem_" + std::to_string(::getpid()) + "_" + name)) {
    std::ofstream(path_) << text;
  }
  ~TempFile() { std::filesystem::remove(path_); }
  TempFile(const TempFile&) = delete;
  TempFile& operator=(const TempFile&) = delete;
  const std::filesystem::path& path() const { return path_; }

 private:
  std::filesystem::path path_;
};

std::string errorOf(const std::function<void()>& f) {
  try {
    f();
  } catch (const mesh::MeshError& e) {
    return e.what();
  }
  return "";
}

TEST(BeamFiles, ReadsIndicesSkippingBlankAndCommentLines) {
  const TempFile f("ok.fix0", "# clamped\n0\n  3 \n\n12\r\n");
  EXPECT_EQ(readVertexList(f.path(), 13), (std::vector<std::uint32_t>{0, 3, 12}));
  const TempFile tip("ok.tip", "7\n");
  EXPECT_EQ(readTipVertex(tip.path(), 8), 7u);
}

TEST(BeamFiles, BadInputNamesFileAndLine) {
  const TempFile word("word.fix0", "1\nx2\n");
  EXPECT_NE(errorOf([&] { readVertexList(word.path()); }).find("word.fix0:2: expected a non-negative"), std::string::npos);
  const TempFile negative("neg.fix0", "-1\n");
  EXPECT_NE(errorOf([&] { readVertexList(negative.path()); }).find("neg.fix0:1:"), std::string::npos);
  const TempFile trailing("trail.fix0", "1 2\n");
  EXPECT_NE(errorOf([&] { readVertexList(trailing.path()); }).find("trail.fix0:1: unexpected text"), std::string::npos);
  const TempFile range("range.fix0", "0\n5\n");
  EXPECT_NE(errorOf([&] { readVertexList(range.path(), 5); }).find("range.fix0:2: vertex index 5 >= vertex count 5"),
            std::string::npos);
  const TempFile two("two.tip", "1\n2\n");
  EXPECT_NE(errorOf([&] { readTipVertex(two.path()); }).find("expected exactly one"), std::string::npos);
  EXPECT_NE(errorOf([] { readVertexList("/nonexistent/dir/a.fix0"); }).find("a.fix0:0: cannot open"), std::string::npos);
}

TEST(BeamFiles, BenchmarkListsMatchReferenceCounts) {
  MFEM_REQUIRE_SHARED("beam_benchmark/b40.fix0", fix0);
  // REFERENCE.md: b40 has 1025 vertices, 25 fixed (the x = 0 face, 5 x 5), tip vertex 1012.
  EXPECT_EQ(readVertexList(fix0, 1025).size(), 25u);
  EXPECT_EQ(readTipVertex(fix0.parent_path() / "b40.tip", 1025), 1012u);
}

}  // namespace
}  // namespace mfem::fem
