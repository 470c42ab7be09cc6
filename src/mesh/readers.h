#pragma once
// The per-format readers behind loadMesh (internal; include load_mesh.h instead).
// Each takes the whole file's bytes and its name for messages, and returns the file's content as a
// RawMesh (volumes) or SurfaceMesh (surfaces); all checks shared by formats happen in finishMesh.
#include "load_mesh.h"
#include "raw_mesh.h"
#include "tetrahedralize.h"

#include <filesystem>
#include <string>
#include <string_view>

namespace mfem::mesh {

RawMesh readQuartetTet(std::string_view text, const std::string& file);  // "tet NV NT"
RawMesh readHaptOff(std::string_view text, const std::string& file);     // "NV NT", x y z s
RawMesh readTetGen(const std::filesystem::path& nodeOrEle);              // .node + .ele pair
RawMesh readGmsh(std::string_view bytes, const std::string& file);       // v1, 2.2 ascii/binary, 4.1 ascii
RawMesh readVtkLegacy(std::string_view bytes, const std::string& file);  // ASCII and BINARY
RawMesh readVtu(std::string_view bytes, const std::string& file);        // XML UnstructuredGrid
RawMesh readMedit(std::string_view text, const std::string& file);       // .mesh

SurfaceMesh readObj(std::string_view text, const std::string& file);
SurfaceMesh readOffSurface(std::string_view text, const std::string& file);
SurfaceMesh readStl(std::string_view bytes, const std::string& file);  // ASCII or binary, welded
SurfaceMesh readPly(std::string_view bytes, const std::string& file);

}  // namespace mfem::mesh
