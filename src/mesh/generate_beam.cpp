#include "generate_beam.h"

#include "raw_mesh.h"
#include "text_scanner.h"

#include <cmath>

namespace mfem::mesh {
namespace {

// Cube corners c = dx + 2 dy + 4 dz. Even cubes keep the central tet {1,2,4,7}, odd ones {0,3,5,6};
// the four corner tets are each cut-off corner with its three neighbours; all positively oriented.
constexpr int kEven[5][4] = {{1, 2, 4, 7}, {0, 1, 2, 4}, {3, 1, 7, 2}, {5, 1, 4, 7}, {6, 2, 7, 4}};
constexpr int kOdd[5][4] = {{0, 5, 3, 6}, {1, 0, 5, 3}, {2, 0, 3, 6}, {4, 0, 6, 5}, {7, 6, 3, 5}};

}  // namespace

TetMesh generateBeam(int nx, int ny, int nz, double lx, double ly, double lz) {
  constexpr long long kMaxPoints = 1LL << 24;
  if (nx < 2 || ny < 2 || nz < 2) throwAt("beam", 0, "each lattice count must be at least 2");
  if (static_cast<long long>(nx) * ny * nz > kMaxPoints) throwAt("beam", 0, "lattice larger than 2^24 points");
  for (double l : {lx, ly, lz})
    if (!(l > 0.0) || !std::isfinite(l)) throwAt("beam", 0, "each length must be positive and finite");
  RawMesh m;
  m.file = "beam";
  const auto id = [&](int i, int j, int k) { return static_cast<std::int64_t>(i + nx * (j + ny * k)); };
  for (int k = 0; k < nz; ++k)
    for (int j = 0; j < ny; ++j)
      for (int i = 0; i < nx; ++i)
        addVertex(m, {lx * i / (nx - 1), ly * j / (ny - 1), lz * k / (nz - 1)}, 0);
  for (int k = 0; k + 1 < nz; ++k)
    for (int j = 0; j + 1 < ny; ++j)
      for (int i = 0; i + 1 < nx; ++i) {
        std::int64_t c[8];
        for (int b = 0; b < 8; ++b) c[b] = id(i + (b & 1), j + ((b >> 1) & 1), k + ((b >> 2) & 1));
        const auto& split = (i + j + k) % 2 == 0 ? kEven : kOdd;
        for (const auto& t : split) addTet(m, {c[t[0]], c[t[1]], c[t[2]], c[t[3]]}, 0);
      }
  return finishMesh(std::move(m));
}

}  // namespace mfem::mesh
