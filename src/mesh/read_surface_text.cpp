// Text surface formats: Wavefront .obj (v, f with v/vt/vn forms, negative indices, polygons fanned)
// and polygon .off (OFF/COFF/NOFF header). ASCII .stl lives with binary .stl in read_stl.cpp.
#include "readers.h"
#include "text_scanner.h"

namespace mfem::mesh {
namespace {

// Fan-triangulates a polygon of 0-based indices.
void addPolygon(SurfaceMesh& s, const std::vector<unsigned>& poly) {
  for (std::size_t k = 2; k < poly.size(); ++k) s.triangles.push_back({poly[0], poly[k - 1], poly[k]});
}

unsigned objIndex(const TextScanner& sc, std::string_view field, std::size_t vertices) {
  const std::int64_t i = sc.parseInteger(field.substr(0, field.find('/')), "face vertex index");
  const auto n = static_cast<std::int64_t>(vertices);
  const std::int64_t v = i < 0 ? n + i : i - 1;  // negative: relative to the vertices read so far
  if (i == 0 || v < 0 || v >= n)
    sc.fail("face uses vertex " + std::to_string(i) + " but " + std::to_string(n) + " vertices precede it (1-based)");
  return static_cast<unsigned>(v);
}

}  // namespace

SurfaceMesh readObj(std::string_view text, const std::string& file) {
  TextScanner sc(text, file, '#');
  SurfaceMesh s;
  std::string_view line;
  std::vector<unsigned> poly;
  while (sc.nextLine(line)) {
    const auto f = splitFields(line);
    if (f[0] == "v") {
      if (f.size() < 4) sc.fail("a 'v' line needs x y z");
      s.position.push_back({sc.parseReal(f[1], "x"), sc.parseReal(f[2], "y"), sc.parseReal(f[3], "z")});
    } else if (f[0] == "f") {
      if (f.size() < 4) sc.fail("a face needs at least 3 vertices");
      poly.clear();
      for (std::size_t k = 1; k < f.size(); ++k) poly.push_back(objIndex(sc, f[k], s.position.size()));
      addPolygon(s, poly);
    }  // vt, vn, g, o, s, usemtl, mtllib, l, ...: not needed for the volume
  }
  return s;
}

SurfaceMesh readOffSurface(std::string_view text, const std::string& file) {
  TextScanner sc(text, file, '#');
  const std::string_view key = sc.token("OFF header");
  if (key.find("OFF") == std::string_view::npos) sc.fail("expected an OFF header");
  if (key.find("4") != std::string_view::npos || key.find("n") != std::string_view::npos)
    sc.fail("only 3-D OFF files are supported");
  const bool colours = key.starts_with("C"), normals = key.find("NOFF") != std::string_view::npos;
  const bool texture = key.starts_with("ST");
  SurfaceMesh s;
  const std::size_t nv = sc.count("vertex count", 6), nf = sc.count("face count", 6);
  sc.integer("edge count");
  s.position.reserve(nv);
  for (std::size_t i = 0; i < nv; ++i) {
    const double x = sc.real("x"), y = sc.real("y"), z = sc.real("z");
    s.position.push_back({x, y, z});
    for (int k = 0; k < (normals ? 3 : 0) + (colours ? 4 : 0) + (texture ? 2 : 0); ++k) sc.real("vertex attribute");
  }
  std::vector<unsigned> poly;
  for (std::size_t i = 0; i < nf; ++i) {
    const std::int64_t k = sc.integer("face size");
    if (k < 3 || k > 1024) sc.fail("face size must be 3..1024, found " + std::to_string(k));
    poly.clear();
    for (std::int64_t j = 0; j < k; ++j) {
      const std::int64_t v = sc.integer("face vertex index");
      if (v < 0 || v >= static_cast<std::int64_t>(nv))
        sc.fail("face " + std::to_string(i) + " uses vertex " + std::to_string(v) + " but the file has " + std::to_string(nv) + " vertices (0-based)");
      poly.push_back(static_cast<unsigned>(v));
    }
    addPolygon(s, poly);
    sc.skipRestOfLine();  // optional colour values after the indices
  }
  return s;
}

}  // namespace mfem::mesh
