#include "load_mesh.h"

#include "file_bytes.h"
#include "readers.h"
#include "sniff_format.h"
#include "text_scanner.h"

namespace mfem::mesh {
namespace {

TetMesh loadSurface(Format f, std::string_view bytes, const std::string& name, const LoadOptions& options) {
  SurfaceMesh s;
  switch (f) {
    case Format::Obj: s = readObj(bytes, name); break;
    case Format::OffSurface: s = readOffSurface(bytes, name); break;
    case Format::Stl: s = readStl(bytes, name); break;
    case Format::Ply: s = readPly(bytes, name); break;
    default: throwAt(name, 0, "not a surface format");
  }
  return tetrahedralize(s, options, name);
}

}  // namespace

TetMesh loadMesh(const std::filesystem::path& file, const LoadOptions& options) {
  const std::string name = file.string();
  const std::string bytes = readFileBytes(file);
  const Format f = sniffFormat(bytes, file);
  switch (f) {
    case Format::QuartetTet: return finishMesh(readQuartetTet(bytes, name));
    case Format::HaptOff: return finishMesh(readHaptOff(bytes, name));
    case Format::TetGen: return finishMesh(readTetGen(file));
    case Format::Gmsh: return finishMesh(readGmsh(bytes, name));
    case Format::VtkLegacy: return finishMesh(readVtkLegacy(bytes, name));
    case Format::Vtu: return finishMesh(readVtu(bytes, name));
    case Format::Medit: return finishMesh(readMedit(bytes, name));
    case Format::Obj:
    case Format::OffSurface:
    case Format::Stl:
    case Format::Ply: return loadSurface(f, bytes, name, options);
    case Format::Unknown: break;
  }
  throwAt(name, 1, "unrecognised mesh format (expected .tet, .off, .node/.ele, .msh, .vtk, .vtu, .mesh, .obj, .stl or .ply content)");
}

}  // namespace mfem::mesh
