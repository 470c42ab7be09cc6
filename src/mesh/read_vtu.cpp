// VTK XML UnstructuredGrid (.vtu, or .vtk holding XML) through tinyxml2; arrays ascii, binary
// (base64) or binary + zlib; one Piece.
#include "readers.h"
#include "text_scanner.h"
#include "vtk_cells.h"
#include "vtk_xml_data.h"

#include <tinyxml2.h>

#include <algorithm>
#include <cmath>
#include <cstring>

namespace mfem::mesh {
namespace {

using tinyxml2::XMLElement;

struct Vtu {
  XmlArrayCodec codec;
  std::string file;
};

std::size_t lineOf(const XMLElement* e) { return static_cast<std::size_t>(std::max(0, e->GetLineNum())); }

std::string attr(const XMLElement* e, const char* name) {
  const char* v = e->Attribute(name);
  return v ? v : "";
}

const XMLElement* child(const Vtu& v, const XMLElement* parent, const char* name) {
  const XMLElement* e = parent->FirstChildElement(name);
  if (!e) throwAt(v.file, lineOf(parent), std::string("missing <") + name + "> element");
  return e;
}

// The values of one DataArray, with the file line of each (ascii) or of the element (binary).
// maxValues: the most values the Piece's counts allow; a compressed array claiming more bytes than
// that many 8-byte values is refused before it is inflated.
std::vector<double> arrayValues(const Vtu& v, const XMLElement* a, std::uint64_t maxValues,
                                std::vector<std::size_t>* lines = nullptr) {
  const std::string format = attr(a, "format"), type = attr(a, "type");
  const char* text = a->GetText();
  const std::string_view body = text ? text : "";
  XmlArrayCodec codec = v.codec;
  codec.line = lineOf(a);
  codec.maxBytes = std::min<std::uint64_t>(kMaxInflatedBytes, std::min<std::uint64_t>(maxValues, kMaxInflatedBytes) * 8);
  if (format == "ascii") {
    TextScanner sc(body, v.file, 0, codec.line);
    std::vector<double> out;
    while (const auto tok = sc.tryToken()) {
      out.push_back(sc.parseReal(*tok, "array value"));
      if (lines) lines->push_back(sc.lineNumber());
    }
    return out;
  }
  if (format == "binary") {
    std::vector<double> out = binaryValues(decodeBinaryArray(body, codec), type, codec);
    if (lines) lines->assign(out.size(), codec.line);
    return out;
  }
  if (format == "appended") throwAt(v.file, codec.line, "appended DataArrays are not supported (save inline)");
  throwAt(v.file, codec.line, "unknown DataArray format '" + format.substr(0, 40) + "'");
}

std::vector<std::int64_t> arrayIntegers(const Vtu& v, const XMLElement* a, std::uint64_t maxValues,
                                        std::vector<std::size_t>* lines = nullptr) {
  constexpr double kMaxIndex = 9.0e15;  // exactly representable in a double
  const std::vector<double> d = arrayValues(v, a, maxValues, lines);
  std::vector<std::int64_t> out(d.size());
  for (std::size_t i = 0; i < d.size(); ++i) {
    if (!(std::abs(d[i]) < kMaxIndex) || d[i] != std::floor(d[i]))
      throwAt(v.file, lineOf(a), "expected integers in DataArray '" + attr(a, "Name") + "'");
    out[i] = static_cast<std::int64_t>(d[i]);
  }
  return out;
}

const XMLElement* namedArray(const Vtu& v, const XMLElement* parent, const char* name) {
  for (const XMLElement* a = parent->FirstChildElement("DataArray"); a; a = a->NextSiblingElement("DataArray"))
    if (attr(a, "Name") == name) return a;
  throwAt(v.file, lineOf(parent), std::string("missing DataArray '") + name + "'");
}

std::int64_t pieceCount(const Vtu& v, const XMLElement* piece, const char* name) {
  std::int64_t n = -1;
  if (piece->QueryInt64Attribute(name, &n) != tinyxml2::XML_SUCCESS || n < 0)
    throwAt(v.file, lineOf(piece), std::string("<Piece> needs a non-negative ") + name);
  return n;
}

void readPoints(const Vtu& v, const XMLElement* piece, RawMesh& m) {
  const auto n = static_cast<std::size_t>(pieceCount(v, piece, "NumberOfPoints"));
  const XMLElement* a = child(v, child(v, piece, "Points"), "DataArray");
  if (a->IntAttribute("NumberOfComponents", 1) != 3) throwAt(v.file, lineOf(a), "Points must have 3 components");
  std::vector<std::size_t> lines;
  const std::vector<double> xyz = arrayValues(v, a, 3 * std::uint64_t{n}, &lines);
  if (xyz.size() % 3 != 0 || xyz.size() / 3 != n)
    throwAt(v.file, lineOf(a), "Points holds " + std::to_string(xyz.size()) + " values, NumberOfPoints=" +
                                   std::to_string(n) + " needs 3 per point");
  for (std::size_t i = 0; i < n; ++i) addVertex(m, {xyz[3 * i], xyz[3 * i + 1], xyz[3 * i + 2]}, lines[3 * i]);
}

void readCells(const Vtu& v, const XMLElement* piece, RawMesh& m) {
  const auto n = static_cast<std::size_t>(pieceCount(v, piece, "NumberOfCells"));
  const XMLElement* cells = child(v, piece, "Cells");
  std::vector<std::size_t> lines;
  const auto ends = arrayIntegers(v, namedArray(v, cells, "offsets"), n);
  const auto types = arrayIntegers(v, namedArray(v, cells, "types"), n);
  const std::int64_t last = ends.empty() ? 0 : std::max<std::int64_t>(0, *std::max_element(ends.begin(), ends.end()));
  const auto conn = arrayIntegers(v, namedArray(v, cells, "connectivity"), static_cast<std::uint64_t>(last), &lines);
  if (ends.size() != n || types.size() != n)
    throwAt(v.file, lineOf(cells), "NumberOfCells=" + std::to_string(n) + " but offsets has " + std::to_string(ends.size()) +
                                       " and types " + std::to_string(types.size()) + " entries");
  std::vector<std::int64_t> begin(1, 0);
  begin.insert(begin.end(), ends.begin(), ends.end());
  appendVtkTets(m, conn, begin, types, lines, lineOf(cells));
}

void readScalar(const Vtu& v, const XMLElement* piece, RawMesh& m) {
  const XMLElement* pd = piece->FirstChildElement("PointData");
  if (!pd) return;
  const std::string preferred = attr(pd, "Scalars");
  const XMLElement* pick = nullptr;
  for (const XMLElement* a = pd->FirstChildElement("DataArray"); a; a = a->NextSiblingElement("DataArray"))
    if (a->IntAttribute("NumberOfComponents", 1) == 1 && (!pick || attr(a, "Name") == preferred)) pick = a;
  if (!pick) return;
  m.scalar = arrayValues(v, pick, m.position.size());
  if (m.scalar.size() != m.position.size())
    throwAt(v.file, lineOf(pick), "point scalar has " + std::to_string(m.scalar.size()) + " values for " +
                                      std::to_string(m.position.size()) + " points");
}

Vtu readRoot(const XMLElement* root, const std::string& file) {
  Vtu v{{file, 0, false, false, false}, file};
  if (!root || std::strcmp(root->Name(), "VTKFile") != 0) throwAt(file, 1, "not a VTK XML file (no <VTKFile> root)");
  if (attr(root, "type") != "UnstructuredGrid")
    throwAt(file, lineOf(root), "only VTKFile type=\"UnstructuredGrid\" holds tetrahedra");
  v.codec.bigEndian = attr(root, "byte_order") == "BigEndian";
  const std::string header = attr(root, "header_type"), compressor = attr(root, "compressor");
  if (!header.empty() && header != "UInt32" && header != "UInt64") throwAt(file, lineOf(root), "unknown header_type " + header);
  v.codec.header64 = header == "UInt64";
  if (!compressor.empty() && compressor != "vtkZLibDataCompressor")
    throwAt(file, lineOf(root), "unsupported compressor " + compressor.substr(0, 40) + " (only zlib)");
  v.codec.zlib = !compressor.empty();
  return v;
}

}  // namespace

RawMesh readVtu(std::string_view bytes, const std::string& file) {
  tinyxml2::XMLDocument doc;
  if (doc.Parse(bytes.data(), bytes.size()) != tinyxml2::XML_SUCCESS)
    throwAt(file, static_cast<std::size_t>(std::max(0, doc.ErrorLineNum())), std::string("XML error: ") + doc.ErrorStr());
  const XMLElement* root = doc.RootElement();
  const Vtu v = readRoot(root, file);
  const XMLElement* piece = child(v, child(v, root, "UnstructuredGrid"), "Piece");
  if (piece->NextSiblingElement("Piece")) throwAt(file, lineOf(piece), "only single-Piece files are supported");
  RawMesh m;
  m.file = file;
  readPoints(v, piece, m);
  readCells(v, piece, m);
  readScalar(v, piece, m);
  return m;
}

}  // namespace mfem::mesh
