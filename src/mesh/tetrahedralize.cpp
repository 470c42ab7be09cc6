#include "tetrahedralize.h"

#include "raw_mesh.h"
#include "text_scanner.h"

#include "tetgen_child.h"

#include <cmath>
#include <cstdio>

namespace mfem::mesh {
namespace {

// Keeps only vertices some triangle uses (an OBJ may carry interior nodes TetGen would insert).
SurfaceMesh compact(const SurfaceMesh& in, const std::string& file) {
  constexpr unsigned kUnused = ~0u;
  std::vector<unsigned> id(in.position.size(), kUnused);
  SurfaceMesh out;
  for (const auto& t : in.triangles) {
    glm::uvec3 n;
    for (int k = 0; k < 3; ++k) {
      if (t[k] >= in.position.size()) throwAt(file, 0, "surface triangle uses a vertex out of range");
      if (id[t[k]] == kUnused) {
        id[t[k]] = static_cast<unsigned>(out.position.size());
        out.position.push_back(in.position[t[k]]);
      }
      n[k] = id[t[k]];
    }
    if (n[0] != n[1] && n[1] != n[2] && n[0] != n[2]) out.triangles.push_back(n);
  }
  return out;
}

// TetGen works on a copy centred and scaled to unit bbox diagonal, so that its switches need no
// exponents and its tolerances see the same scale for a 1 cm bar and a 200 m logo.
struct Frame {
  glm::dvec3 centre{0.0};
  double scale = 1.0;
};

Frame unitFrame(const SurfaceMesh& s) {
  glm::dvec3 lo = s.position.front(), hi = lo;
  for (const auto& p : s.position) {
    lo = glm::min(lo, p);
    hi = glm::max(hi, p);
  }
  return {(lo + hi) * 0.5, glm::length(hi - lo)};
}

RawMesh toRaw(const TetgenOutput& out, const Frame& fr, const std::string& file) {
  RawMesh m;
  m.file = file;
  for (std::size_t i = 0; i < out.xyz.size() / 3; ++i)
    addVertex(m, fr.centre + fr.scale * glm::dvec3(out.xyz[3 * i], out.xyz[3 * i + 1], out.xyz[3 * i + 2]), 0);
  for (const auto& t : out.tets) addTet(m, {t[0], t[1], t[2], t[3]}, 0);
  return m;
}

}  // namespace

TetMesh tetrahedralize(const SurfaceMesh& surface, const LoadOptions& options, const std::string& file) {
  constexpr double kMinQuality = 1.1;  // TetGen may not terminate below ~1.0 (its documented bound is > 1)
  if (!(options.tetgenQuality >= kMinQuality) || !std::isfinite(options.tetgenQuality))
    throwAt(file, 0, "TetGen quality bound must be >= 1.1");
  if (!(options.tetgenMaxVolume >= 0.0) || !std::isfinite(options.tetgenMaxVolume))
    throwAt(file, 0, "TetGen maximum volume must be >= 0");
  const SurfaceMesh s = compact(surface, file);
  if (s.triangles.size() < 4) throwAt(file, 0, "the surface has fewer than 4 triangles: nothing to fill");
  for (const auto& p : s.position)
    if (!std::isfinite(p.x) || !std::isfinite(p.y) || !std::isfinite(p.z)) throwAt(file, 0, "surface vertex with a non-finite coordinate");
  const Frame fr = unitFrame(s);
  if (!(fr.scale > 0.0)) throwAt(file, 0, "the surface has zero extent");
  char switches[128];
  if (options.tetgenMaxVolume > 0.0) {
    constexpr double kMinUnitVolume = 1e-9;  // ~1e9 tets in the unit box: far beyond any use here
    const double unitVolume = options.tetgenMaxVolume / (fr.scale * fr.scale * fr.scale);
    std::snprintf(switches, sizeof switches, "p%sq%.4fa%.12fQ", options.tetgenKeepSurface ? "Y" : "",
                  options.tetgenQuality, std::max(unitVolume, kMinUnitVolume));
  } else {
    std::snprintf(switches, sizeof switches, "p%sq%.4fQ", options.tetgenKeepSurface ? "Y" : "", options.tetgenQuality);
  }
  std::vector<double> xyz;
  for (const auto& p : s.position)
    for (int k = 0; k < 3; ++k) xyz.push_back((p[k] - fr.centre[k]) / fr.scale);
  std::vector<int> tri;
  for (const auto& t : s.triangles)
    for (int k = 0; k < 3; ++k) tri.push_back(static_cast<int>(t[k]));
  constexpr int kTimeoutSeconds = 300;  // a pathological input must not hang a viewer or a test run
  const TetgenOutput out = runTetgen(xyz, tri, switches, file, kTimeoutSeconds);
  if (out.tets.empty()) throwAt(file, 0, "TetGen produced no tetrahedra (is the surface closed?)");
  return finishMesh(toRaw(out, fr, file));
}

}  // namespace mfem::mesh
