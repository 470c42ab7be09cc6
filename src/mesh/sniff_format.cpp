#include "sniff_format.h"

#include "text_scanner.h"

#include <array>
#include <cstring>

namespace mfem::mesh {
namespace {

bool isBinaryStl(std::string_view b) {
  constexpr std::size_t kHeader = 84, kRecord = 50;  // 80-byte header + uint32 count; 50-byte facets
  if (b.size() < kHeader) return false;
  std::uint32_t n = 0;
  std::memcpy(&n, b.data() + 80, 4);  // little-endian by the format; this project targets x86/ARM LE
  return (b.size() - kHeader) / kRecord == n && (b.size() - kHeader) % kRecord == 0;
}

// First line that is not blank and not a '#' comment, trimmed (at most 4 KiB looked at per line).
std::string_view firstDataLine(std::string_view b) {
  constexpr std::size_t kLook = 1 << 16;
  TextScanner sc(b.substr(0, std::min(b.size(), kLook)), "", '#');
  std::string_view line;
  try {
    if (sc.nextLine(line)) return line;
  } catch (const MeshError&) {
  }
  return {};
}

bool startsWith(std::string_view s, std::string_view p) { return s.substr(0, p.size()) == p; }

Format sniffNumeric(std::string_view line, const std::filesystem::path& file) {
  const auto f = splitFields(line);
  const std::string ext = file.extension().string();
  if (ext == ".node" || ext == ".ele") return Format::TetGen;
  if (f.size() == 2) return Format::HaptOff;
  if (f.size() == 3 || f.size() == 4) return Format::TetGen;
  return Format::Unknown;
}

Format sniffText(std::string_view b, const std::filesystem::path& file) {
  std::size_t i = 0;
  if (startsWith(b, "\xEF\xBB\xBF")) i = 3;  // UTF-8 byte order mark
  while (i < b.size() && std::strchr(" \t\r\n", b[i]) && b[i] != '\0') ++i;
  const std::string_view s = b.substr(i);
  if (startsWith(s, "<")) return Format::Vtu;
  if (startsWith(s, "# vtk DataFile")) return Format::VtkLegacy;
  if (startsWith(s, "$MeshFormat") || startsWith(s, "$NOD") || startsWith(s, "$Comments")) return Format::Gmsh;
  if (startsWith(s, "MeshVersionFormatted")) return Format::Medit;
  if (startsWith(s, "solid")) return Format::Stl;
  if (startsWith(s, "ply")) return Format::Ply;
  const std::string_view line = firstDataLine(b);
  const auto f = splitFields(line);
  if (f.empty()) return Format::Unknown;
  if (f[0] == "MeshVersionFormatted") return Format::Medit;
  if (f[0] == "tet") return Format::QuartetTet;
  for (const char* off : {"OFF", "COFF", "NOFF", "CNOFF", "STOFF"})
    if (startsWith(f[0], off)) return Format::OffSurface;
  static constexpr std::array<std::string_view, 11> kObj = {"v", "vn", "vt", "f", "o", "g", "s", "mtllib", "usemtl", "l", "vp"};
  for (auto k : kObj)
    if (f[0] == k) return Format::Obj;
  if (f[0].find_first_not_of("0123456789+-") == std::string_view::npos) return sniffNumeric(line, file);
  return Format::Unknown;
}

}  // namespace

Format sniffFormat(std::string_view bytes, const std::filesystem::path& file) {
  if (isBinaryStl(bytes)) return Format::Stl;
  return sniffText(bytes, file);
}

const char* formatName(Format f) {
  switch (f) {
    case Format::QuartetTet: return "Quartet .tet";
    case Format::HaptOff: return "HAPT tetrahedral .off";
    case Format::TetGen: return "TetGen .node/.ele";
    case Format::Gmsh: return "gmsh .msh";
    case Format::VtkLegacy: return "VTK legacy";
    case Format::Vtu: return "VTK XML .vtu";
    case Format::Medit: return "medit .mesh";
    case Format::Obj: return "OBJ surface";
    case Format::OffSurface: return "OFF surface";
    case Format::Stl: return "STL surface";
    case Format::Ply: return "PLY surface";
    case Format::Unknown: break;
  }
  return "unknown";
}

}  // namespace mfem::mesh
