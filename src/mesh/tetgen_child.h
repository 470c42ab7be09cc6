#pragma once
// Runs TetGen's tetrahedralize() in a forked child process. TetGen 1.5.0 (Debian's libtet) frees its
// memory twice when it rejects an input (self-intersecting facets, ...) and so crashes instead of
// throwing; in a child, a crash, an exit() or a hang past the time limit becomes a MeshError.
#include <array>
#include <string>
#include <vector>

namespace mfem::mesh {

struct TetgenOutput {
  std::vector<double> xyz;             // #points x 3
  std::vector<std::array<int, 4>> tets;  // #tets x 4 0-based point indices, TetGen's order
};

// xyz: #points x 3; triangles: #facets x 3 0-based indices; switches e.g. "pq1.5a0.001Q".
// Throws MeshError("file:0: TetGen ...") when TetGen fails, crashes or runs past timeoutSeconds.
TetgenOutput runTetgen(const std::vector<double>& xyz, const std::vector<int>& triangles, const std::string& switches,
                       const std::string& file, int timeoutSeconds);

}  // namespace mfem::mesh
