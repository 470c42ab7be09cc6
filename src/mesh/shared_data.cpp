#include "shared_data.h"

#include <cstdlib>

namespace mfem::mesh {

std::filesystem::path sharedDataDir() {
  if (const char* env = std::getenv("MFEM_SHARED_DATA"); env && *env) return env;
  return MFEM_SHARED_DATA_DIR;
}

}  // namespace mfem::mesh
