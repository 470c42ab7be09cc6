#include "app/vtu_writer.h"

#include <fstream>
#include <stdexcept>

namespace mfem::app {
namespace {

void scalarArray(std::ostream& out, const char* name, const std::vector<double>& v) {
  out << "        <DataArray type=\"Float64\" Name=\"" << name << "\" format=\"ascii\">\n";
  for (double s : v) out << ' ' << s;
  out << "\n        </DataArray>\n";
}

void vectorArray(std::ostream& out, const char* name, const std::vector<glm::dvec3>& v) {
  out << "        <DataArray type=\"Float64\" Name=\"" << name << "\" NumberOfComponents=\"3\" format=\"ascii\">\n";
  for (const glm::dvec3& p : v) out << ' ' << p.x << ' ' << p.y << ' ' << p.z << '\n';
  out << "        </DataArray>\n";
}

void cells(std::ostream& out, const std::vector<glm::uvec4>& tets) {
  out << "      <Cells>\n        <DataArray type=\"Int64\" Name=\"connectivity\" format=\"ascii\">\n";
  for (const glm::uvec4& t : tets) out << ' ' << t.x << ' ' << t.y << ' ' << t.z << ' ' << t.w << '\n';
  out << "        </DataArray>\n        <DataArray type=\"Int64\" Name=\"offsets\" format=\"ascii\">\n";
  for (std::size_t i = 1; i <= tets.size(); ++i) out << ' ' << 4 * i;
  out << "\n        </DataArray>\n        <DataArray type=\"UInt8\" Name=\"types\" format=\"ascii\">\n";
  for (std::size_t i = 0; i < tets.size(); ++i) out << " 10";  // VTK_TETRA
  out << "\n        </DataArray>\n      </Cells>\n";
}

}  // namespace

void writeVtu(std::ostream& out, const std::vector<glm::uvec4>& tets, const std::vector<glm::dvec3>& position,
              const PointFields& f) {
  const std::size_t n = position.size();
  if (f.displacement.size() != n || f.strainEnergy.size() != n || f.vonMises.size() != n || f.detF.size() != n)
    throw std::invalid_argument("writeVtu: point field length differs from #points");
  out.precision(17);
  out << "<?xml version=\"1.0\"?>\n"
         "<VTKFile type=\"UnstructuredGrid\" version=\"1.0\" byte_order=\"LittleEndian\" header_type=\"UInt64\">\n"
         "  <UnstructuredGrid>\n"
      << "    <Piece NumberOfPoints=\"" << n << "\" NumberOfCells=\"" << tets.size() << "\">\n"
      << "      <PointData Scalars=\"von_mises\" Vectors=\"displacement\">\n";
  vectorArray(out, "displacement", f.displacement);
  scalarArray(out, "strain_energy_density", f.strainEnergy);
  scalarArray(out, "von_mises", f.vonMises);
  scalarArray(out, "det_F", f.detF);
  out << "      </PointData>\n      <Points>\n";
  vectorArray(out, "Points", position);
  out << "      </Points>\n";
  cells(out, tets);
  out << "    </Piece>\n  </UnstructuredGrid>\n</VTKFile>\n";
}

void writeVtu(const std::filesystem::path& file, const std::vector<glm::uvec4>& tets,
              const std::vector<glm::dvec3>& position, const PointFields& fields) {
  std::ofstream out(file);
  if (out) writeVtu(out, tets, position, fields);
  if (!out) throw std::runtime_error(file.string() + ": cannot write");
}

}  // namespace mfem::app
