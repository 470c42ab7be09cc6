#pragma once
// Decides a file's format from its first bytes (the extension only breaks the one tie the content
// cannot: a 2-number header is HAPT .off unless the file is named .node/.ele).
#include <cstdint>
#include <filesystem>
#include <string_view>

namespace mfem::mesh {

enum class Format : std::uint8_t {
  QuartetTet, HaptOff, TetGen, Gmsh, VtkLegacy, Vtu, Medit,  // volumes
  Obj, OffSurface, Stl, Ply,                                 // surfaces (tetrahedralised)
  Unknown
};

Format sniffFormat(std::string_view bytes, const std::filesystem::path& file);
const char* formatName(Format f);

}  // namespace mfem::mesh
