// medit/INRIA .mesh (ASCII): a token stream of keywords, each followed by a count and records.
#include "readers.h"
#include "text_scanner.h"

#include <map>

namespace mfem::mesh {
namespace {

// Tokens per record of the element keywords we skip (indices + ref).
const std::map<std::string_view, int>& skippedKeywords() {
  static const std::map<std::string_view, int> k = {
      {"Edges", 3}, {"Triangles", 4}, {"Quadrilaterals", 5}, {"Hexahedra", 9}, {"Prisms", 7}, {"Pyramids", 6}};
  return k;
}
// Tokens per record of non-element sections we skip.
const std::map<std::string_view, int>& dataKeywords() {
  static const std::map<std::string_view, int> k = {
      {"Corners", 1}, {"RequiredVertices", 1}, {"Ridges", 1}, {"RequiredEdges", 1}, {"RequiredTriangles", 1},
      {"Normals", 3}, {"Tangents", 3}, {"NormalAtVertices", 2}, {"TangentAtVertices", 2}};
  return k;
}

void skipRecords(TextScanner& sc, std::size_t n, int tokens) {
  for (std::size_t i = 0; i < n; ++i)
    for (int k = 0; k < tokens; ++k) sc.token("record value");
}

void readVertices(TextScanner& sc, RawMesh& m) {
  const std::size_t n = sc.count("vertex count", 8);
  m.position.reserve(m.position.size() + n);
  for (std::size_t i = 0; i < n; ++i) {
    const double x = sc.real("x"), y = sc.real("y"), z = sc.real("z");
    addVertex(m, {x, y, z}, sc.lineNumber());
    sc.integer("vertex reference");
  }
}

void readTetrahedra(TextScanner& sc, RawMesh& m) {
  const std::size_t n = sc.count("tetrahedron count", 10);
  m.tets.reserve(m.tets.size() + n);
  for (std::size_t i = 0; i < n; ++i) {
    std::array<std::int64_t, 4> t{};
    for (auto& v : t) v = sc.integer("vertex index");
    addTet(m, t, sc.lineNumber());
    sc.integer("tetrahedron reference");
  }
}

}  // namespace

RawMesh readMedit(std::string_view text, const std::string& file) {
  TextScanner sc(text, file, '#');
  RawMesh m;
  m.file = file;
  m.indexBase = 1;
  while (const auto tok = sc.tryToken()) {
    const std::string_view kw = *tok;
    if (kw == "End") break;
    if (kw == "MeshVersionFormatted") {
      sc.integer("version");
    } else if (kw == "Dimension") {
      if (sc.integer("dimension") != 3) sc.fail("only 3-dimensional .mesh files are supported");
    } else if (kw == "Vertices") {
      readVertices(sc, m);
    } else if (kw == "Tetrahedra") {
      readTetrahedra(sc, m);
    } else if (const auto s = skippedKeywords().find(kw); s != skippedKeywords().end()) {
      const std::size_t n = sc.count("element count", 2 * static_cast<std::size_t>(s->second));
      skipRecords(sc, n, s->second);
      m.report.skippedElements += n;
    } else if (const auto d = dataKeywords().find(kw); d != dataKeywords().end()) {
      skipRecords(sc, sc.count("record count", 2 * static_cast<std::size_t>(d->second)), d->second);
    } else {
      sc.fail("unknown .mesh keyword '" + std::string(kw.substr(0, 40)) + "'");
    }
  }
  return m;
}

}  // namespace mfem::mesh
