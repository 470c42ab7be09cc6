#pragma once
// Small files that claim huge contents, for the limits tests (every one is a few KB to ~1 MB).
#include <string>
#include <vector>

namespace mfem::test {

struct HugeClaim {
  std::string name;        // file name; its extension picks the reader (loadMesh sniffs content)
  std::string bytes;       // the whole file
  std::string reasonPart;  // a fragment the MeshError must contain
};

// One file per format whose header claims 2^31 vertices (or 2^31 tets) and holds a handful.
// The TetGen entry is the .node half; its .ele partner is the entry after it.
std::vector<HugeClaim> hugeVertexClaims();

// VTU files whose zlib-compressed Points array inflates to 512 MiB: one whose block header says
// so honestly (the Piece has 4 points), one whose header claims 96 bytes, one claiming 10^5
// blocks of 64 KiB backed by a few bytes.
std::vector<HugeClaim> vtuZlibBombs();

}  // namespace mfem::test
