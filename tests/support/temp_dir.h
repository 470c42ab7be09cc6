#pragma once
// A temporary folder for one test, removed (with everything in it) on destruction. Named
// mfem_<tag>_<random>, the tag defaulting to the running gtest's name.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <random>
#include <string>

namespace mfem::test {

class TempDir {
 public:
  explicit TempDir(std::string tag = "") {
    if (tag.empty()) {
      const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
      tag = info ? info->name() : "test";
    }
    std::random_device rd;
    dir_ = std::filesystem::temp_directory_path() / ("mfem_" + tag + "_" + std::to_string(rd()));
    std::filesystem::create_directories(dir_);
  }
  ~TempDir() {
    std::error_code ec;
    std::filesystem::remove_all(dir_, ec);
  }
  TempDir(const TempDir&) = delete;
  TempDir& operator=(const TempDir&) = delete;

  // Writes bytes to dir/name (creating sub-folders) and returns the path.
  std::filesystem::path write(const std::string& name, const std::string& bytes) const {
    const auto p = dir_ / name;
    std::filesystem::create_directories(p.parent_path());
    std::ofstream(p, std::ios::binary | std::ios::trunc) << bytes;
    return p;
  }
  const std::filesystem::path& path() const { return dir_; }

 private:
  std::filesystem::path dir_;
};

}  // namespace mfem::test
