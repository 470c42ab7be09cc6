// libFuzzer entry for one mesh reader; MFEM_FUZZ_READER (a string) names it (see read_as.h).
// A MeshError is the expected answer to bad input; any other exception escapes and libFuzzer
// reports it as a crash, like a signal, a sanitizer report or a timeout.
#include "read_as.h"
#include "tet_mesh.h"

#include <cstddef>
#include <cstdint>
#include <string_view>

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  try {
    mfem::fuzz::readAs(MFEM_FUZZ_READER, std::string_view(reinterpret_cast<const char*>(data), size));
  } catch (const mfem::mesh::MeshError&) {
  }
  return 0;
}
