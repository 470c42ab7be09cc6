#include "write_tet.h"

#include "text_scanner.h"

#include <charconv>
#include <fstream>

namespace mfem::mesh {
namespace {

void put(std::ostream& out, double v) {
  char buf[32];
  const auto r = std::to_chars(buf, buf + sizeof buf, v);  // shortest exact representation
  out.write(buf, r.ptr - buf);
}

}  // namespace

void writeTet(const TetMesh& mesh, std::ostream& out) {
  const bool withScalar = !mesh.scalar.empty();
  out << "tet " << mesh.position.size() << ' ' << mesh.tets.size() << '\n';
  for (std::size_t i = 0; i < mesh.position.size(); ++i) {
    const glm::dvec3& p = mesh.position[i];
    put(out, p.x);
    out << ' ';
    put(out, p.y);
    out << ' ';
    put(out, p.z);
    if (withScalar) {
      out << ' ';
      put(out, mesh.scalar[i]);
    }
    out << '\n';
  }
  for (const auto& t : mesh.tets) out << t[0] << ' ' << t[1] << ' ' << t[2] << ' ' << t[3] << '\n';
}

void writeTet(const TetMesh& mesh, const std::filesystem::path& file) {
  std::ofstream out(file, std::ios::binary);
  if (!out) throwAt(file.string(), 0, "cannot open for writing");
  writeTet(mesh, out);
  out.flush();
  if (!out) throwAt(file.string(), 0, "write failed");
}

}  // namespace mfem::mesh
