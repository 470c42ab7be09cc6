#pragma once
// Small hand-made files for the reader tests: a per-test temporary folder removed on destruction.
#include "load_mesh.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <random>
#include <string>

namespace mfem::test {

class TempDir {
 public:
  TempDir() {
    const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
    std::random_device rd;
    dir_ = std::filesystem::temp_directory_path() /
           ("mfem_mesh_" + std::string(info ? info->name() : "test") + "_" + std::to_string(rd()));
    std::filesystem::create_directories(dir_);
  }
  ~TempDir() {
    std::error_code ec;
    std::filesystem::remove_all(dir_, ec);
  }
  TempDir(const TempDir&) = delete;
  TempDir& operator=(const TempDir&) = delete;

  // Writes bytes to dir/name and returns the path.
  std::filesystem::path write(const std::string& name, const std::string& bytes) const {
    const auto p = dir_ / name;
    std::ofstream(p, std::ios::binary) << bytes;
    return p;
  }
  const std::filesystem::path& path() const { return dir_; }

 private:
  std::filesystem::path dir_;
};

// The MeshError message loadMesh throws for file, or "" when it loads.
inline std::string loadError(const std::filesystem::path& file, const mesh::LoadOptions& o = {}) {
  try {
    mesh::loadMesh(file, o);
  } catch (const mesh::MeshError& e) {
    return e.what();
  }
  return "";
}

// A unit cube split into 5 positively oriented tets (the beam generator's even split), as .tet text.
inline std::string cubeTet(const std::string& extraVertexColumn = "") {
  std::string s = "tet 8 5\n";
  for (int c = 0; c < 8; ++c)
    s += std::to_string(c & 1) + " " + std::to_string((c >> 1) & 1) + " " + std::to_string((c >> 2) & 1) +
         extraVertexColumn + "\n";
  return s + "1 2 4 7\n0 1 2 4\n3 1 7 2\n5 1 4 7\n6 2 7 4\n";
}

}  // namespace mfem::test
