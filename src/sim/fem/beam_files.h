#pragma once
// Readers for the cantilever benchmark's vertex lists (/work/shared/data/beam_benchmark):
// `.fix0` holds one 0-based vertex index per line (the clamped vertices), `.tip` exactly one.
// Blank lines and lines starting with '#' are skipped. Throws mfem::mesh::MeshError with
// "file:line: reason" for an unreadable file, a non-integer or negative entry, trailing text on a
// line, an index >= vertexCount (when vertexCount > 0), or (for .tip) not exactly one index.
#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <vector>

namespace mfem::fem {

std::vector<std::uint32_t> readVertexList(const std::filesystem::path& file, std::size_t vertexCount = 0);
std::uint32_t readTipVertex(const std::filesystem::path& file, std::size_t vertexCount = 0);

}  // namespace mfem::fem
