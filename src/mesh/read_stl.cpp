// STL, binary (decided by size: 84 + 50 n bytes, even when the header starts with "solid") or
// ASCII; identical vertex positions are welded so TetGen sees a closed surface.
#include "file_bytes.h"
#include "readers.h"
#include "text_scanner.h"

#include <map>

namespace mfem::mesh {
namespace {

constexpr std::size_t kStlHeader = 84;  // 80-byte header + uint32 triangle count
constexpr std::size_t kStlRecord = 50;  // normal, 3 vertices (float32), uint16 attribute

SurfaceMesh weld(const std::vector<glm::dvec3>& corners) {
  SurfaceMesh s;
  std::map<std::array<double, 3>, unsigned> index;
  std::vector<unsigned> id(corners.size());
  for (std::size_t i = 0; i < corners.size(); ++i) {
    const std::array<double, 3> key{corners[i].x, corners[i].y, corners[i].z};
    const auto [it, fresh] = index.emplace(key, static_cast<unsigned>(s.position.size()));
    if (fresh) s.position.push_back(corners[i]);
    id[i] = it->second;
  }
  for (std::size_t t = 0; t + 2 < id.size(); t += 3) s.triangles.push_back({id[t], id[t + 1], id[t + 2]});
  return s;
}

std::vector<glm::dvec3> binaryCorners(std::string_view bytes, const std::string& file) {
  ByteReader br(bytes, file, 0, false);
  br.skip(80);
  const auto n = br.read<std::uint32_t>();
  if (bytes.size() != kStlHeader + kStlRecord * std::size_t{n}) throwAt(file, 0, "binary STL size does not match its triangle count");
  std::vector<glm::dvec3> corners;
  corners.reserve(3 * std::size_t{n});
  for (std::uint32_t t = 0; t < n; ++t) {
    br.skip(12);  // facet normal: recomputed from the vertices by TetGen
    for (int k = 0; k < 3; ++k) {
      const float x = br.read<float>(), y = br.read<float>(), z = br.read<float>();
      corners.push_back({x, y, z});
    }
    br.skip(2);
  }
  return corners;
}

std::vector<glm::dvec3> asciiCorners(std::string_view text, const std::string& file) {
  TextScanner sc(text, file, 0);
  sc.expect("solid");
  std::vector<glm::dvec3> corners;
  while (const auto tok = sc.tryToken()) {
    if (*tok != "vertex") continue;
    const double x = sc.real("x"), y = sc.real("y"), z = sc.real("z");
    corners.push_back({x, y, z});
  }
  if (corners.size() % 3 != 0) sc.fail("ASCII STL vertex count is not a multiple of 3 (truncated facet?)");
  return corners;
}

}  // namespace

SurfaceMesh readStl(std::string_view bytes, const std::string& file) {
  bool binary = false;
  if (bytes.size() >= kStlHeader) {
    std::uint32_t n = 0;
    std::memcpy(&n, bytes.data() + 80, 4);
    binary = (bytes.size() - kStlHeader) % kStlRecord == 0 && (bytes.size() - kStlHeader) / kStlRecord == n;
  }
  return weld(binary ? binaryCorners(bytes, file) : asciiCorners(bytes, file));
}

}  // namespace mfem::mesh
