#pragma once
// Where the test suite finds data: the project's own data/ and the shared third-party datasets
// in ../shared/data (overridable with MFEM_SHARED_DATA). Tests that need a shared file skip with a
// clear message when it is absent: MFEM_REQUIRE_SHARED("liver/liver.msh", path);
#include "mesh/shared_data.h"

#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>
#include <string>

namespace mfem::test {

inline std::filesystem::path sharedDataDir() { return mesh::sharedDataDir(); }
inline std::filesystem::path projectDataDir() { return MFEM_DATA_DIR; }
inline std::filesystem::path sharedFile(const std::string& rel) { return sharedDataDir() / rel; }

}  // namespace mfem::test

// Declares `std::filesystem::path var` = shared file `rel`, or skips the test when it is absent.
#define MFEM_REQUIRE_SHARED(rel, var)                                                      \
  const std::filesystem::path var = ::mfem::test::sharedFile(rel);                         \
  if (!std::filesystem::exists(var))                                                       \
  GTEST_SKIP() << "shared dataset " << var.string()                                        \
               << " not found (set MFEM_SHARED_DATA to the folder holding shared/data)"
