// Replays every input the fuzzers found (tests/fuzz/regressions/<reader>/<file>) through the same
// reader entry as the fuzz target (read_as.h): each must be refused with a MeshError naming the
// file, not crash, hang or throw anything else. Also checks that the hand-made seeds are valid
// meshes, so the fuzzers start from inputs that reach the end of each reader.
#include "read_as.h"
#include "tet_mesh.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>
#include <vector>

namespace mfem::fuzz {
namespace {

namespace fs = std::filesystem;

std::string bytesOf(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), {}};
}

// Regular files under dir/<reader>/ for every reader, sorted, as (reader, path).
std::vector<std::pair<std::string, fs::path>> inputsUnder(const fs::path& dir) {
  std::vector<std::pair<std::string, fs::path>> out;
  for (const std::string& reader : readerNames()) {
    if (!fs::is_directory(dir / reader)) continue;
    for (const auto& e : fs::directory_iterator(dir / reader))
      if (e.is_regular_file()) out.emplace_back(reader, e.path());
  }
  std::sort(out.begin(), out.end());
  return out;
}

// The MeshError message, "" when the input loads; other exceptions propagate (and fail the test).
std::string errorOf(const std::string& reader, const fs::path& p) {
  try {
    readAs(reader, bytesOf(p));
  } catch (const mesh::MeshError& e) {
    return e.what();
  }
  return "";
}

TEST(FuzzRegression, EveryFoundInputGivesAMeshError) {
  const auto inputs = inputsUnder(fs::path(MFEM_FUZZ_DIR) / "regressions");
  if (inputs.empty()) GTEST_SKIP() << "no regression inputs under " << MFEM_FUZZ_DIR << "/regressions";
  for (const auto& [reader, path] : inputs) {
    SCOPED_TRACE(reader + " " + path.string());
    const std::string message = errorOf(reader, path);
    EXPECT_FALSE(message.empty()) << "the input loads, it was expected to be refused";
    EXPECT_EQ(message.rfind("fuzz-input", 0), 0u) << "message does not start with the file name: " << message;
  }
}

TEST(FuzzRegression, EveryHandMadeSeedLoads) {
  const auto seeds = inputsUnder(fs::path(MFEM_FUZZ_DIR) / "corpus");
  ASSERT_FALSE(seeds.empty()) << "no seeds under " << MFEM_FUZZ_DIR << "/corpus";
  std::vector<std::string> covered;
  for (const auto& [reader, path] : seeds) {
    EXPECT_EQ(errorOf(reader, path), "") << reader << " seed " << path;
    covered.push_back(reader);
  }
  for (const std::string& reader : readerNames())
    EXPECT_NE(std::find(covered.begin(), covered.end(), reader), covered.end()) << "no seed for reader " << reader;
}

TEST(FuzzRegression, UnknownReaderNameIsAnError) { EXPECT_THROW(readAs("nope", "x"), std::invalid_argument); }

}  // namespace
}  // namespace mfem::fuzz
