// gmsh .msh: v1 ($NOD/$ELM), 2.2 ASCII and binary, 4.1 ASCII. Node ids may be sparse; tets are
// stored by id and mapped to indices once every node is known.
#include "file_bytes.h"
#include "gmsh_elements.h"
#include "readers.h"
#include "text_scanner.h"

#include <unordered_map>

namespace mfem::mesh {
namespace {

struct Gmsh {
  TextScanner sc;
  RawMesh m;
  std::unordered_map<std::int64_t, std::int64_t> index;  // node id -> position index
  double version = 1.0;
  bool binary = false;
  bool bigEndian = false;
};

void addNode(Gmsh& g, std::int64_t id, const glm::dvec3& p, std::size_t line) {
  if (!g.index.emplace(id, static_cast<std::int64_t>(g.m.position.size())).second)
    throwAt(g.m.file, line, "node id " + std::to_string(id) + " is defined twice");
  addVertex(g.m, p, line);
}

// Keeps a tet (4 or 10 nodes), counts anything else as skipped.
void addElement(Gmsh& g, int type, const std::int64_t* nodes, std::size_t line) {
  if (type == kGmshTet4 || type == kGmshTet10) {
    addTet(g.m, {nodes[0], nodes[1], nodes[2], nodes[3]}, line);
    if (type == kGmshTet10) ++g.m.report.reducedQuadraticTets;
  } else {
    ++g.m.report.skippedElements;
  }
}

int elementNodes(const TextScanner& sc, std::int64_t type) {
  const int n = type > 0 && type < 1000 ? gmshNodesPerElement(static_cast<int>(type)) : 0;
  if (n == 0) sc.fail("unknown gmsh element type " + std::to_string(type));
  return n;
}

void readFormat(Gmsh& g) {
  g.version = g.sc.real("format version");
  const std::int64_t fileType = g.sc.integer("file type");
  if (g.sc.integer("data size") != 8) g.sc.fail("only 8-byte reals are supported");
  g.binary = fileType == 1;
  if (g.binary) {
    if (g.version >= 3.0) g.sc.fail("binary gmsh 4 files are not supported (save as 4.1 ASCII or 2.2)");
    g.sc.skipRestOfLine();
    ByteReader br(g.sc.text().substr(g.sc.pos()), g.m.file, g.sc.lineNumber(), false);
    const auto one = br.read<std::int32_t>();
    if (one != 1 && one != 0x01000000) g.sc.fail("binary gmsh endianness marker is not 1");
    g.bigEndian = one != 1;
    g.sc.advanceTo(g.sc.pos() + 4);
  }
  g.sc.expect("$EndMeshFormat");
}

void readNodesAscii(Gmsh& g) {
  const std::size_t n = g.sc.count("node count", 8);
  g.m.position.reserve(n);
  for (std::size_t i = 0; i < n; ++i) {
    const std::int64_t id = g.sc.integer("node id");
    const double x = g.sc.real("x"), y = g.sc.real("y"), z = g.sc.real("z");
    addNode(g, id, {x, y, z}, g.sc.lineNumber());
  }
}

void readNodesBinary(Gmsh& g) {
  const std::size_t n = g.sc.count("node count", 28);
  g.sc.skipRestOfLine();
  const std::size_t line = g.sc.lineNumber();
  ByteReader br(g.sc.text().substr(g.sc.pos()), g.m.file, line, g.bigEndian);
  for (std::size_t i = 0; i < n; ++i) {
    const auto id = br.read<std::int32_t>();
    const double x = br.read<double>(), y = br.read<double>(), z = br.read<double>();
    addNode(g, id, {x, y, z}, line);
  }
  g.sc.advanceTo(g.sc.pos() + br.pos());
}

void readNodes4(Gmsh& g) {
  const std::size_t blocks = g.sc.count("entity block count", 8);
  const std::size_t total = g.sc.count("node count", 8);
  g.sc.integer("min node tag");
  g.sc.integer("max node tag");
  g.m.position.reserve(total);
  for (std::size_t b = 0; b < blocks; ++b) {
    const std::int64_t dim = g.sc.integer("entity dimension");
    g.sc.integer("entity tag");
    const std::int64_t parametric = g.sc.integer("parametric flag");
    const std::size_t n = g.sc.count("nodes in block", 8);
    if (dim < 0 || dim > 3) g.sc.fail("entity dimension must be 0..3");
    std::vector<std::int64_t> tags(n);
    for (auto& t : tags) t = g.sc.integer("node tag");
    for (std::size_t i = 0; i < n; ++i) {
      const double x = g.sc.real("x"), y = g.sc.real("y"), z = g.sc.real("z");
      for (std::int64_t k = 0; parametric != 0 && k < dim; ++k) g.sc.real("parametric coordinate");
      addNode(g, tags[i], {x, y, z}, g.sc.lineNumber());
    }
  }
  if (g.m.position.size() != total) g.sc.fail("the $Nodes header claims " + std::to_string(total) + " nodes but the blocks hold " + std::to_string(g.m.position.size()));
}

void readElementsAscii(Gmsh& g, bool v1) {
  const std::size_t n = g.sc.count("element count", 8);
  std::int64_t nodes[125];
  for (std::size_t i = 0; i < n; ++i) {
    g.sc.integer("element id");
    const std::int64_t type = g.sc.integer("element type");
    const std::size_t line = g.sc.lineNumber();
    int nn = elementNodes(g.sc, type);
    if (v1) {
      g.sc.integer("physical region");
      g.sc.integer("elementary region");
      if (g.sc.integer("node count") != nn) g.sc.fail("node count does not match element type " + std::to_string(type));
    } else {
      const std::int64_t tags = g.sc.integer("tag count");
      if (tags < 0 || tags > 64) g.sc.fail("implausible tag count " + std::to_string(tags));
      for (std::int64_t t = 0; t < tags; ++t) g.sc.integer("tag");
    }
    for (int k = 0; k < nn; ++k) nodes[k] = g.sc.integer("node id");
    addElement(g, static_cast<int>(type), nodes, line);
  }
}

void readElementsBinary(Gmsh& g) {
  const std::size_t n = g.sc.count("element count", 12);
  g.sc.skipRestOfLine();
  const std::size_t line = g.sc.lineNumber();
  ByteReader br(g.sc.text().substr(g.sc.pos()), g.m.file, line, g.bigEndian);
  std::int64_t nodes[125];
  for (std::size_t done = 0; done < n;) {
    const auto type = br.read<std::int32_t>();
    const auto follow = br.read<std::int32_t>();
    const auto tags = br.read<std::int32_t>();
    const int nn = elementNodes(g.sc, type);
    if (follow <= 0 || static_cast<std::size_t>(follow) > n - done || tags < 0 || tags > 64)
      throwAt(g.m.file, line, "corrupt binary element block header");
    for (std::int32_t e = 0; e < follow; ++e) {
      br.skip(4 * (1 + static_cast<std::size_t>(tags)));
      for (int k = 0; k < nn; ++k) nodes[k] = br.read<std::int32_t>();
      addElement(g, type, nodes, line);
    }
    done += static_cast<std::size_t>(follow);
  }
  g.sc.advanceTo(g.sc.pos() + br.pos());
}

void readElements4(Gmsh& g) {
  const std::size_t blocks = g.sc.count("entity block count", 8);
  const std::size_t total = g.sc.count("element count", 4);
  g.sc.integer("min element tag");
  g.sc.integer("max element tag");
  std::size_t seen = 0;
  std::int64_t nodes[125];
  for (std::size_t b = 0; b < blocks; ++b) {
    g.sc.integer("entity dimension");
    g.sc.integer("entity tag");
    const std::int64_t type = g.sc.integer("element type");
    const int nn = elementNodes(g.sc, type);
    const std::size_t n = g.sc.count("elements in block", 4);
    for (std::size_t i = 0; i < n; ++i) {
      g.sc.integer("element tag");
      const std::size_t line = g.sc.lineNumber();
      for (int k = 0; k < nn; ++k) nodes[k] = g.sc.integer("node tag");
      addElement(g, static_cast<int>(type), nodes, line);
    }
    seen += n;
  }
  if (seen != total) g.sc.fail("the $Elements header claims " + std::to_string(total) + " elements but the blocks hold " + std::to_string(seen));
}

void skipSection(Gmsh& g, std::string_view name) {
  const std::string end = "$End" + std::string(name.substr(1));
  std::string upper = "$END" + std::string(name.substr(1));
  for (char& c : upper) c = static_cast<char>(std::toupper(static_cast<unsigned char>(c)));
  const std::size_t at = std::min(g.sc.text().find(end, g.sc.pos()), g.sc.text().find(upper, g.sc.pos()));
  if (at == std::string_view::npos) g.sc.fail("section " + std::string(name.substr(0, 40)) + " is never closed");
  g.sc.advanceTo(at);
  g.sc.token("section end");
}

void readSection(Gmsh& g, std::string_view kw) {
  if (kw == "$MeshFormat") return readFormat(g);
  const bool v1 = g.version < 2.0;
  if (kw == "$NOD" || kw == "$Nodes") {
    if (g.version >= 4.0 && g.version < 4.1) g.sc.fail("gmsh 4.0 is not supported (save as 4.1 or 2.2)");
    g.version >= 4.1 ? readNodes4(g) : g.binary ? readNodesBinary(g) : readNodesAscii(g);
    g.sc.expect(v1 ? "$ENDNOD" : "$EndNodes");
  } else if (kw == "$ELM" || kw == "$Elements") {
    g.version >= 4.1 ? readElements4(g) : g.binary ? readElementsBinary(g) : readElementsAscii(g, v1);
    g.sc.expect(v1 ? "$ENDELM" : "$EndElements");
  } else if (kw.size() > 1 && kw[0] == '$') {
    skipSection(g, kw);
  } else {
    g.sc.fail("expected a $Section keyword, found '" + std::string(kw.substr(0, 40)) + "'");
  }
}

}  // namespace

RawMesh readGmsh(std::string_view bytes, const std::string& file) {
  Gmsh g{TextScanner(bytes, file, 0), {}, {}, 1.0, false, false};
  g.m.file = file;
  while (const auto tok = g.sc.tryToken()) readSection(g, *tok);
  for (std::size_t t = 0; t < g.m.tets.size(); ++t)
    for (auto& id : g.m.tets[t]) {
      const auto it = g.index.find(id);
      if (it == g.index.end())
        throwAt(file, g.m.tetLine[t], "tetrahedron " + std::to_string(t) + " uses node id " + std::to_string(id) +
                                          " which no node defines");
      id = it->second;
    }
  return g.m;
}

}  // namespace mfem::mesh
