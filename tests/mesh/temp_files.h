#pragma once
// Small hand-made files for the reader tests (TempDir from tests/support/temp_dir.h).
#include "load_mesh.h"
#include "temp_dir.h"

#include <filesystem>
#include <string>

namespace mfem::test {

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
