#include "sim/fem/beam_files.h"

#include "mesh/tet_mesh.h"

#include <charconv>
#include <fstream>
#include <string>

namespace mfem::fem {

namespace {
[[noreturn]] void fail(const std::filesystem::path& file, std::size_t line, const std::string& reason) {
  throw mesh::MeshError(file.string() + ":" + std::to_string(line) + ": " + reason);
}

bool isBlank(const std::string& s) { return s.find_first_not_of(" \t\r") == std::string::npos; }
}  // namespace

std::vector<std::uint32_t> readVertexList(const std::filesystem::path& file, std::size_t vertexCount) {
  std::ifstream in(file);
  if (!in) fail(file, 0, "cannot open file");
  std::vector<std::uint32_t> indices;
  std::string text;
  for (std::size_t line = 1; std::getline(in, text); ++line) {
    if (isBlank(text) || text[text.find_first_not_of(" \t")] == '#') continue;
    const char* begin = text.data() + text.find_first_not_of(" \t");
    const char* end = text.data() + text.size();
    std::uint64_t value = 0;
    const auto [rest, ec] = std::from_chars(begin, end, value);
    if (ec != std::errc() || *begin == '-') fail(file, line, "expected a non-negative vertex index, got '" + text + "'");
    if (!isBlank(std::string(rest, end))) fail(file, line, "unexpected text after the index: '" + text + "'");
    if (vertexCount > 0 && value >= vertexCount) {
      fail(file, line, "vertex index " + std::to_string(value) + " >= vertex count " + std::to_string(vertexCount));
    }
    if (value > UINT32_MAX) fail(file, line, "vertex index too large");
    indices.push_back(static_cast<std::uint32_t>(value));
  }
  if (in.bad()) fail(file, 0, "read error");
  return indices;
}

std::uint32_t readTipVertex(const std::filesystem::path& file, std::size_t vertexCount) {
  const std::vector<std::uint32_t> indices = readVertexList(file, vertexCount);
  if (indices.size() != 1) fail(file, 0, "expected exactly one vertex index, found " + std::to_string(indices.size()));
  return indices.front();
}

}  // namespace mfem::fem
