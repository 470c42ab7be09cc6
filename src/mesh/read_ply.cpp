// PLY surfaces: ascii, binary_little_endian and binary_big_endian; the "vertex" element's x y z
// and the "face" element's first list property; other elements and properties are skipped.
#include "file_bytes.h"
#include "readers.h"
#include "text_scanner.h"

namespace mfem::mesh {
namespace {

struct PlyProperty {
  std::string name, type, countType;  // countType non-empty for list properties
};
struct PlyElement {
  std::string name;
  std::size_t count = 0;
  std::vector<PlyProperty> props;
};
struct Ply {
  std::vector<PlyElement> elements;
  std::string format;
  std::size_t bodyStart = 0, bodyLine = 0;
};

std::size_t plyTypeSize(const TextScanner& sc, std::string_view t) {
  if (t == "char" || t == "uchar" || t == "int8" || t == "uint8") return 1;
  if (t == "short" || t == "ushort" || t == "int16" || t == "uint16") return 2;
  if (t == "int" || t == "uint" || t == "int32" || t == "uint32" || t == "float" || t == "float32") return 4;
  if (t == "double" || t == "float64") return 8;
  sc.fail("unknown PLY type '" + std::string(t.substr(0, 40)) + "'");
}

Ply readHeader(TextScanner& sc) {
  Ply p;
  if (sc.line("ply magic") != "ply") sc.fail("expected 'ply'");
  for (;;) {
    const auto f = splitFields(sc.line("PLY header line (no end_header?)"));
    if (f[0] == "end_header") break;
    if (f[0] == "format" && f.size() >= 2) p.format = f[1];
    else if (f[0] == "element" && f.size() == 3) p.elements.push_back({std::string(f[1]), 0, {}});
    else if (f[0] == "property" && !p.elements.empty() && f.size() == 3) p.elements.back().props.push_back({std::string(f[2]), std::string(f[1]), ""});
    else if (f[0] == "property" && !p.elements.empty() && f.size() == 5 && f[1] == "list")
      p.elements.back().props.push_back({std::string(f[4]), std::string(f[3]), std::string(f[2])});
    else if (f[0] != "comment" && f[0] != "obj_info") sc.fail("unexpected PLY header line");
    if (f[0] == "element") {
      const std::int64_t n = sc.parseInteger(f[2], "element count");
      if (n < 0) sc.fail("negative element count");
      sc.checkCount(static_cast<std::uint64_t>(n), 1, "elements");
      p.elements.back().count = static_cast<std::size_t>(n);
    }
  }
  for (const auto& e : p.elements) {
    if (e.count > 0 && e.props.empty()) sc.fail("PLY element '" + e.name.substr(0, 40) + "' has no properties");
    for (const auto& pr : e.props) {
      plyTypeSize(sc, pr.type);  // validates the type names before the body is read
      if (!pr.countType.empty()) plyTypeSize(sc, pr.countType);
    }
  }
  if (p.format != "ascii" && p.format != "binary_little_endian" && p.format != "binary_big_endian")
    sc.fail("unknown PLY format '" + p.format.substr(0, 40) + "'");
  p.bodyStart = sc.pos();
  p.bodyLine = sc.lineNumber() + 1;
  return p;
}

// Reads values one at a time from an ascii or binary body.
class PlyBody {
 public:
  PlyBody(const Ply& p, std::string_view bytes, const std::string& file)
      : ascii_(p.format == "ascii"), sc_(bytes.substr(p.bodyStart), file, 0, p.bodyLine),
        br_(bytes.substr(p.bodyStart), file, p.bodyLine, p.format == "binary_big_endian") {}
  double value(std::string_view type) {
    if (ascii_) return sc_.real("PLY value");
    if (type == "char" || type == "int8") return br_.read<std::int8_t>();
    if (type == "uchar" || type == "uint8") return br_.read<std::uint8_t>();
    if (type == "short" || type == "int16") return br_.read<std::int16_t>();
    if (type == "ushort" || type == "uint16") return br_.read<std::uint16_t>();
    if (type == "int" || type == "int32") return br_.read<std::int32_t>();
    if (type == "uint" || type == "uint32") return br_.read<std::uint32_t>();
    if (type == "float" || type == "float32") return br_.read<float>();
    return br_.read<double>();
  }
  [[noreturn]] void fail(const std::string& why) const { sc_.fail(why); }

 private:
  bool ascii_;
  TextScanner sc_;
  ByteReader br_;
};

void readElement(PlyBody& body, const PlyElement& e, SurfaceMesh& s) {
  const bool isVertex = e.name == "vertex", isFace = e.name == "face";
  std::vector<unsigned> poly;
  for (std::size_t i = 0; i < e.count; ++i) {
    glm::dvec3 p(0.0);
    bool faceDone = false;
    for (const auto& pr : e.props) {
      if (pr.countType.empty()) {
        const double v = body.value(pr.type);
        if (isVertex && (pr.name == "x" || pr.name == "y" || pr.name == "z")) p[pr.name[0] - 'x'] = v;
        continue;
      }
      const double n = body.value(pr.countType);
      if (!(n >= 0 && n <= 1024)) body.fail("PLY list length must be 0..1024");
      poly.clear();
      for (int k = 0; k < static_cast<int>(n); ++k) {
        const double v = body.value(pr.type);
        if (!(v >= 0 && v < static_cast<double>(s.position.size()))) body.fail("face uses a vertex index out of range");
        poly.push_back(static_cast<unsigned>(v));
      }
      if (isFace && !faceDone)
        for (std::size_t k = 2; k < poly.size(); ++k) s.triangles.push_back({poly[0], poly[k - 1], poly[k]});
      faceDone = true;
    }
    if (isVertex) s.position.push_back(p);
  }
}

}  // namespace

SurfaceMesh readPly(std::string_view bytes, const std::string& file) {
  TextScanner sc(bytes, file, 0);
  const Ply p = readHeader(sc);
  PlyBody body(p, bytes, file);
  SurfaceMesh s;
  for (const auto& e : p.elements) readElement(body, e, s);
  return s;
}

}  // namespace mfem::mesh
