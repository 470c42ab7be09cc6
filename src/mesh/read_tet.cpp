// Quartet .tet and HAPT tetrahedral .off: the same body (vertex lines, then 0-based tet lines)
// behind different headers.
#include "readers.h"
#include "text_scanner.h"

namespace mfem::mesh {
namespace {

constexpr std::size_t kMinVertexLineBytes = 6;  // "0 0 0\n"
constexpr std::size_t kMinTetLineBytes = 8;     // "0 1 2 3\n"

void readVertices(TextScanner& sc, std::size_t nv, RawMesh& m) {
  bool withScalar = false;
  for (std::size_t i = 0; i < nv; ++i) {
    const auto f = splitFields(sc.line("vertex line " + std::to_string(i)));
    if (i == 0) withScalar = f.size() == 4;
    if (f.size() != (withScalar ? 4u : 3u))
      sc.fail("vertex " + std::to_string(i) + " has " + std::to_string(f.size()) + " numbers, expected " +
              (withScalar ? "4 (x y z s: the first vertex has a scalar, so all must)" : "3 (x y z)"));
    addVertex(m, {sc.parseReal(f[0], "x"), sc.parseReal(f[1], "y"), sc.parseReal(f[2], "z")}, sc.lineNumber());
    if (withScalar) m.scalar.push_back(sc.parseReal(f[3], "scalar"));
  }
}

void readTets(TextScanner& sc, std::size_t nt, RawMesh& m) {
  for (std::size_t i = 0; i < nt; ++i) {
    const auto f = splitFields(sc.line("tetrahedron line " + std::to_string(i)));
    if (f.size() != 4)
      sc.fail("tetrahedron " + std::to_string(i) + " has " + std::to_string(f.size()) + " numbers, expected 4");
    std::array<std::int64_t, 4> t{};
    for (int k = 0; k < 4; ++k) t[k] = sc.parseInteger(f[k], "vertex index");
    addTet(m, t, sc.lineNumber());
  }
  std::string_view extra;
  if (sc.nextLine(extra))
    sc.fail("unexpected data after the " + std::to_string(nt) + " tetrahedra the header announces (wrong count?)");
}

RawMesh readBody(TextScanner& sc, std::size_t nv, std::size_t nt) {
  sc.checkCount(nv, kMinVertexLineBytes, "vertices");
  sc.checkCount(nt, kMinTetLineBytes, "tetrahedra");
  if (nv * kMinVertexLineBytes + nt * kMinTetLineBytes > sc.remaining())
    sc.fail("the header claims " + std::to_string(nv) + " vertices and " + std::to_string(nt) +
            " tetrahedra, more than the rest of the file can hold: wrong counts or truncated file");
  RawMesh m;
  m.file = sc.file();
  m.position.reserve(nv);
  m.tets.reserve(nt);
  readVertices(sc, nv, m);
  readTets(sc, nt, m);
  return m;
}

}  // namespace

RawMesh readQuartetTet(std::string_view text, const std::string& file) {
  TextScanner sc(text, file);
  const auto f = splitFields(sc.line("the 'tet NV NT' header"));
  if (f.size() != 3 || f[0] != "tet") sc.fail("expected the header 'tet NV NT'");
  return readBody(sc, sc.parseCount(f[1], "vertex count"), sc.parseCount(f[2], "tetrahedron count"));
}

RawMesh readHaptOff(std::string_view text, const std::string& file) {
  TextScanner sc(text, file);
  const auto f = splitFields(sc.line("the 'NV NT' header"));
  if (f.size() != 2) sc.fail("expected the header 'NV NT' of a tetrahedral .off");
  return readBody(sc, sc.parseCount(f[0], "vertex count"), sc.parseCount(f[1], "tetrahedron count"));
}

}  // namespace mfem::mesh
