#pragma once
// Where the third-party datasets are: $MFEM_SHARED_DATA when set and non-empty, else the build's
// MFEM_SHARED_DATA_DIR (../shared/data beside the clone). The one lookup of that folder, for the
// tools, the benchmarks and the tests.
#include <filesystem>

namespace mfem::mesh {

std::filesystem::path sharedDataDir();

}  // namespace mfem::mesh
