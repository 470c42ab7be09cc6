// VTK legacy UNSTRUCTURED_GRID, ASCII or BINARY (big-endian payloads right after the keyword line).
// Old-style CELLS (count + ids per cell) and 5.1 OFFSETS/CONNECTIVITY; FIELD blocks anywhere;
// only type 10 (and 24, reduced to its corners) is kept.
#include "file_bytes.h"
#include "readers.h"
#include "text_scanner.h"
#include "vtk_cells.h"

#include <cmath>

namespace mfem::mesh {
namespace {

struct Vtk {
  explicit Vtk(TextScanner s) : sc(std::move(s)) {}
  TextScanner sc;
  bool binary = false;
  RawMesh m;
  std::vector<std::int64_t> cells, offsets, types;
  std::vector<std::size_t> cellLines;
  std::size_t cellsLine = 0;
  bool pointData = false;
  std::size_t dataCount = 0;  // tuples in the current POINT_DATA / CELL_DATA
};

std::size_t typeSize(const Vtk& v, std::string_view t) {
  if (t == "unsigned_char" || t == "char" || t == "bit") return 1;
  if (t == "short" || t == "unsigned_short") return 2;
  if (t == "int" || t == "unsigned_int" || t == "float" || t == "vtktypeint32" || t == "vtktypeuint32" || t == "vtkIdType") return 4;
  if (t == "long" || t == "unsigned_long" || t == "double" || t == "vtktypeint64" || t == "vtktypeuint64") return 8;
  v.sc.fail("unknown VTK data type '" + std::string(t.substr(0, 40)) + "'");
}

double readBinaryValue(ByteReader& br, std::string_view t, std::size_t size) {
  const bool isSigned = t == "char" || t == "short" || t == "int" || t == "long" || t.starts_with("vtktypeint") || t == "vtkIdType";
  if (t == "float") return br.read<float>();
  if (t == "double") return br.read<double>();
  switch (size) {
    case 1: return isSigned ? br.read<std::int8_t>() : br.read<std::uint8_t>();
    case 2: return isSigned ? br.read<std::int16_t>() : br.read<std::uint16_t>();
    case 4: return isSigned ? br.read<std::int32_t>() : br.read<std::uint32_t>();
    default: return isSigned ? static_cast<double>(br.read<std::int64_t>()) : static_cast<double>(br.read<std::uint64_t>());
  }
}

std::uint64_t product(const Vtk& v, std::uint64_t a, std::uint64_t b) {
  if (a != 0 && b > v.sc.remaining() / a) v.sc.fail("array size " + std::to_string(a) + " x " + std::to_string(b) + " cannot fit in the file");
  return a * b;
}

// n values of type t; ascii reals are checked for finiteness by the scanner, binary ones by finishMesh.
std::vector<double> readValues(Vtk& v, std::uint64_t n, std::string_view t, std::vector<std::size_t>* lines = nullptr) {
  const std::size_t size = typeSize(v, t);
  v.sc.checkCount(n, v.binary ? size : 2, "values");
  std::vector<double> out(n);
  if (!v.binary) {
    for (auto& x : out) {
      x = v.sc.real("value");
      if (lines) lines->push_back(v.sc.lineNumber());
    }
    return out;
  }
  v.sc.skipRestOfLine();
  const std::size_t line = v.sc.lineNumber();
  ByteReader br(v.sc.text().substr(v.sc.pos()), v.m.file, line, true);
  for (auto& x : out) x = readBinaryValue(br, t, size);
  if (lines) lines->assign(n, line);
  v.sc.advanceTo(v.sc.pos() + br.pos());
  return out;
}

std::vector<std::int64_t> readIntegers(Vtk& v, std::uint64_t n, std::string_view t, std::vector<std::size_t>* lines = nullptr) {
  constexpr double kMaxIndex = 9.0e15;  // exactly representable in a double
  const std::vector<double> d = readValues(v, n, t, lines);
  std::vector<std::int64_t> out(d.size());
  for (std::size_t i = 0; i < d.size(); ++i) {
    if (!(std::abs(d[i]) < kMaxIndex) || d[i] != std::floor(d[i])) v.sc.fail("expected an integer in a cell array");
    out[i] = static_cast<std::int64_t>(d[i]);
  }
  return out;
}

void readPoints(Vtk& v) {
  const std::size_t n = v.sc.count("point count", v.binary ? 12 : 6);
  const std::string type(v.sc.token("point data type"));
  std::vector<std::size_t> lines;
  const std::vector<double> xyz = readValues(v, std::uint64_t{n} * 3, type, &lines);
  v.m.position.resize(n);
  v.m.positionLine.resize(n);
  for (std::size_t i = 0; i < n; ++i) {
    v.m.position[i] = {xyz[3 * i], xyz[3 * i + 1], xyz[3 * i + 2]};
    v.m.positionLine[i] = lines[3 * i];
  }
}

bool nextLineStartsWith(const Vtk& v, std::string_view word) {
  const std::string_view t = v.sc.text();
  std::size_t p = t.find('\n', v.sc.pos());
  if (p == std::string_view::npos) return false;
  p = t.find_first_not_of(" \t\r\n", p);
  return p != std::string_view::npos && t.substr(p, word.size()) == word;
}

void readCells(Vtk& v) {
  const std::size_t n = v.sc.count("cell count", 0);
  const std::size_t size = v.sc.count("cell list size", 0);
  v.cellsLine = v.sc.lineNumber();
  if (nextLineStartsWith(v, "OFFSETS")) {  // VTK 5.1: CELLS nOffsets nConnectivity
    v.sc.expect("OFFSETS");
    v.offsets = readIntegers(v, n, v.sc.token("offset type"));
    v.sc.expect("CONNECTIVITY");
    v.cells = readIntegers(v, size, v.sc.token("connectivity type"), &v.cellLines);
    return;
  }
  std::vector<std::size_t> lines;
  const std::vector<std::int64_t> list = readIntegers(v, size, "int", &lines);
  v.offsets.assign(1, 0);
  v.cells.reserve(list.size());
  for (std::size_t c = 0, at = 0; c < n; ++c) {
    if (at >= list.size() || list[at] < 0 || list[at] >= static_cast<std::int64_t>(list.size() - at))
      throwAt(v.m.file, at < lines.size() ? lines[at] : v.cellsLine,
              "cell " + std::to_string(c) + " runs past the CELLS list (wrong count?)");
    const auto len = static_cast<std::size_t>(list[at]);
    v.cells.insert(v.cells.end(), list.begin() + static_cast<std::ptrdiff_t>(at + 1), list.begin() + static_cast<std::ptrdiff_t>(at + 1 + len));
    v.cellLines.insert(v.cellLines.end(), len, lines[at]);
    at += 1 + len;
    v.offsets.push_back(static_cast<std::int64_t>(v.cells.size()));
    if (c + 1 == n && at != list.size()) throwAt(v.m.file, v.cellsLine, "CELLS list size does not match its cells");
  }
}

// METADATA runs to the next blank line.
void skipMetadata(Vtk& v) {
  v.sc.skipRestOfLine();
  while (v.sc.remaining() > 0) {
    const std::size_t start = v.sc.pos();
    v.sc.skipRestOfLine();
    if (v.sc.text().substr(start, v.sc.pos() - start).find_first_not_of(" \t\r\n") == std::string_view::npos) return;
  }
}

void readField(Vtk& v) {
  v.sc.token("field name");
  const std::size_t arrays = v.sc.count("field array count", 8);
  for (std::size_t a = 0; a < arrays; ++a) {
    v.sc.token("array name");
    const std::size_t comps = v.sc.count("component count", 0);
    const std::size_t tuples = v.sc.count("tuple count", 0);
    const std::string type(v.sc.token("array type"));
    std::vector<double> values = readValues(v, product(v, comps, tuples), type);
    if (v.pointData && comps == 1 && tuples == v.m.position.size() && v.m.scalar.empty()) v.m.scalar = std::move(values);
  }
}

void readAttribute(Vtk& v, std::string_view kw) {
  if (kw == "FIELD") return readField(v);
  v.sc.token("attribute name");
  if (kw == "SCALARS") {
    const std::string type(v.sc.token("scalar type"));
    auto tok = v.sc.tryToken();
    std::size_t comps = 1;
    if (tok && *tok != "LOOKUP_TABLE") {
      comps = static_cast<std::size_t>(v.sc.parseInteger(*tok, "component count"));
      if (comps < 1 || comps > 4) v.sc.fail("SCALARS component count must be 1..4");
      tok = v.sc.tryToken();
    }
    if (!tok || *tok != "LOOKUP_TABLE") v.sc.fail("expected LOOKUP_TABLE after SCALARS");
    v.sc.token("lookup table name");
    std::vector<double> values = readValues(v, product(v, comps, v.dataCount), type);
    if (v.pointData && comps == 1 && v.m.scalar.empty()) v.m.scalar = std::move(values);
    return;
  }
  std::uint64_t per = 0;
  std::string type;
  if (kw == "VECTORS" || kw == "NORMALS") per = 3;
  else if (kw == "TENSORS") per = 9;
  else if (kw == "TEXTURE_COORDINATES") per = v.sc.count("texture dimension", 0);
  else if (kw == "COLOR_SCALARS") { per = v.sc.count("colour components", 0); type = v.binary ? "unsigned_char" : "float"; }
  else if (kw == "LOOKUP_TABLE") { per = 4; v.dataCount = v.sc.count("table size", 0); type = v.binary ? "unsigned_char" : "float"; }
  else v.sc.fail("unsupported VTK keyword '" + std::string(kw.substr(0, 40)) + "'");
  if (type.empty()) type = v.sc.token("data type");
  readValues(v, product(v, per, v.dataCount), type);
}

void readDataHeader(Vtk& v, std::string_view kw) {
  v.pointData = kw == "POINT_DATA";
  v.dataCount = v.sc.count("tuple count", 0);
  if (v.pointData && v.dataCount != v.m.position.size())
    v.sc.fail("POINT_DATA " + std::to_string(v.dataCount) + " does not match the " + std::to_string(v.m.position.size()) + " points");
}

void readHeader(Vtk& v) {
  if (!v.sc.line("VTK header").starts_with("# vtk DataFile")) v.sc.fail("not a VTK legacy file");
  v.sc.skipRestOfLine();  // title line (may be empty)
  const std::string_view enc = v.sc.token("ASCII or BINARY");
  if (enc != "ASCII" && enc != "BINARY") v.sc.fail("expected ASCII or BINARY");
  v.binary = enc == "BINARY";
  v.sc.expect("DATASET");
  if (v.sc.token("dataset type") != "UNSTRUCTURED_GRID") v.sc.fail("only DATASET UNSTRUCTURED_GRID holds tetrahedra");
}

}  // namespace

RawMesh readVtkLegacy(std::string_view bytes, const std::string& file) {
  Vtk v(TextScanner(bytes, file, 0));
  v.m.file = file;
  readHeader(v);
  while (const auto tok = v.sc.tryToken()) {
    const std::string kw(*tok);
    if (kw == "POINTS") readPoints(v);
    else if (kw == "CELLS") readCells(v);
    else if (kw == "CELL_TYPES") v.types = readIntegers(v, v.sc.count("cell count", 0), "int");
    else if (kw == "POINT_DATA" || kw == "CELL_DATA") readDataHeader(v, kw);
    else if (kw == "METADATA") skipMetadata(v);
    else readAttribute(v, kw);
  }
  appendVtkTets(v.m, v.cells, v.offsets, v.types, v.cellLines, v.cellsLine);
  return v.m;
}

}  // namespace mfem::mesh
