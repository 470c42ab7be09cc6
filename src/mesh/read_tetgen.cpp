// TetGen .node/.ele: "n 3 nattr nmarkers" + "id x y z attrs [marker]"; "nt 4|10 nattr" +
// "id n0 n1 n2 n3 [6 more] attrs". The index base is the first node id of the .node file.
#include "file_bytes.h"
#include "readers.h"
#include "text_scanner.h"

namespace mfem::mesh {
namespace {

constexpr std::size_t kMinNodeLineBytes = 8;   // "0 0 0 0\n"
constexpr std::size_t kMinEleLineBytes = 10;   // "0 0 1 2 3\n"

void readNodes(std::string_view text, const std::string& name, RawMesh& m) {
  TextScanner sc(text, name);
  const auto h = splitFields(sc.line(".node header 'n 3 nattr nmarkers'"));
  if (h.size() < 2 || h.size() > 4) sc.fail("expected the .node header 'n 3 [nattr] [nmarkers]'");
  const auto n = sc.parseCount(h[0], "point count");
  if (sc.parseInteger(h[1], "dimension") != 3) sc.fail("only 3-dimensional .node files are supported");
  const std::int64_t nattr = h.size() > 2 ? static_cast<std::int64_t>(sc.parseCount(h[2], "attribute count")) : 0;
  const std::int64_t nmark = h.size() > 3 ? static_cast<std::int64_t>(sc.parseCount(h[3], "marker count")) : 0;
  if (nattr > 64 || nmark > 1) sc.fail("implausible attribute/marker counts in the .node header");
  sc.checkCount(n, kMinNodeLineBytes, "points");
  m.position.reserve(n);
  const auto fields = static_cast<std::size_t>(4 + nattr + nmark);
  for (std::size_t i = 0; i < n; ++i) {
    const auto f = splitFields(sc.line("point line"));
    if (f.size() != fields)
      sc.fail("point line has " + std::to_string(f.size()) + " fields, the header implies " + std::to_string(fields));
    const std::int64_t id = sc.parseInteger(f[0], "point id");
    if (i == 0) {
      if (id != 0 && id != 1) sc.fail("the first point id must be 0 or 1, found " + std::to_string(id));
      m.indexBase = id;
    } else if (id != m.indexBase + static_cast<std::int64_t>(i)) {
      sc.fail("point ids must be consecutive: expected " + std::to_string(m.indexBase + static_cast<std::int64_t>(i)));
    }
    addVertex(m, {sc.parseReal(f[1], "x"), sc.parseReal(f[2], "y"), sc.parseReal(f[3], "z")}, sc.lineNumber());
    if (nattr > 0) m.scalar.push_back(sc.parseReal(f[4], "point attribute"));
  }
}

void readElements(std::string_view text, const std::string& name, RawMesh& m) {
  TextScanner sc(text, name);
  const auto h = splitFields(sc.line(".ele header 'nt 4 nattr'"));
  if (h.empty() || h.size() > 3) sc.fail("expected the .ele header 'ntets [4|10] [nattr]'");
  const auto n = sc.parseCount(h[0], "tetrahedron count");
  const std::int64_t corners = h.size() > 1 ? sc.parseInteger(h[1], "nodes per tetrahedron") : 4;
  if (corners != 4 && corners != 10) sc.fail("nodes per tetrahedron must be 4 or 10");
  const std::int64_t nattr = h.size() > 2 ? static_cast<std::int64_t>(sc.parseCount(h[2], "attribute count")) : 0;
  if (nattr > 64) sc.fail("implausible attribute count in the .ele header");
  sc.checkCount(n, kMinEleLineBytes, "tetrahedra");
  m.tets.reserve(n);
  const auto fields = static_cast<std::size_t>(1 + corners + nattr);
  for (std::size_t i = 0; i < n; ++i) {
    const auto f = splitFields(sc.line("tetrahedron line"));
    if (f.size() != fields)
      sc.fail("tetrahedron line has " + std::to_string(f.size()) + " fields, the header implies " + std::to_string(fields));
    std::array<std::int64_t, 4> t{};
    for (int k = 0; k < 4; ++k) t[k] = sc.parseInteger(f[1 + k], "node index");
    addTet(m, t, sc.lineNumber());
  }
  if (corners == 10) m.report.reducedQuadraticTets = n;
  std::string_view extra;
  if (sc.nextLine(extra)) sc.fail("unexpected data after the " + std::to_string(n) + " tetrahedra the header announces");
}

}  // namespace

RawMesh readTetGen(const std::filesystem::path& nodeOrEle) {
  std::filesystem::path node = nodeOrEle, ele = nodeOrEle;
  node.replace_extension(".node");
  ele.replace_extension(".ele");
  if (nodeOrEle.extension() != ".node" && nodeOrEle.extension() != ".ele")
    throwAt(nodeOrEle.string(), 0, "a TetGen mesh must be named .node or .ele so that its pair can be found");
  RawMesh m;
  readNodes(readFileBytes(node), node.string(), m);
  readElements(readFileBytes(ele), ele.string(), m);
  m.file = ele.string();  // tet lines refer to the .ele file
  return m;
}

}  // namespace mfem::mesh
