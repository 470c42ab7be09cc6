#include "bomb_files.h"

#include <zlib.h>

#include <cstdint>
#include <cstring>
#include <stdexcept>

namespace mfem::test {
namespace {

constexpr const char* kTwo31 = "2147483648";
constexpr std::uint32_t kBombBytes = 512u << 20;

std::string base64(const std::string& in) {
  static constexpr char k[] = "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";
  std::string out;
  std::size_t i = 0;
  for (; i + 2 < in.size(); i += 3) {
    const auto v = std::uint32_t(std::uint8_t(in[i])) << 16 | std::uint32_t(std::uint8_t(in[i + 1])) << 8 | std::uint8_t(in[i + 2]);
    for (int s = 18; s >= 0; s -= 6) out.push_back(k[(v >> s) & 63]);
  }
  if (i < in.size()) {
    const std::uint32_t v = std::uint32_t(std::uint8_t(in[i])) << 16 | (i + 1 < in.size() ? std::uint32_t(std::uint8_t(in[i + 1])) << 8 : 0);
    out.push_back(k[(v >> 18) & 63]);
    out.push_back(k[(v >> 12) & 63]);
    out.push_back(i + 1 < in.size() ? k[(v >> 6) & 63] : '=');
    out.push_back('=');
  }
  return out;
}

// zlib stream of `bytes` zero bytes, deflated in 1 MiB pieces (never holds the inflated data).
std::string deflatedZeros(std::uint32_t bytes) {
  z_stream zs{};
  if (deflateInit(&zs, Z_BEST_COMPRESSION) != Z_OK) throw std::runtime_error("deflateInit");
  const std::string zeros(1u << 20, '\0');
  std::string out, chunk(1u << 16, '\0');
  for (std::uint32_t left = bytes;;) {
    const std::uint32_t n = std::min<std::uint32_t>(left, static_cast<std::uint32_t>(zeros.size()));
    left -= n;
    zs.next_in = reinterpret_cast<Bytef*>(const_cast<char*>(zeros.data()));
    zs.avail_in = n;
    const int flush = left == 0 ? Z_FINISH : Z_NO_FLUSH;
    int rc = Z_OK;
    do {
      zs.next_out = reinterpret_cast<Bytef*>(chunk.data());
      zs.avail_out = static_cast<uInt>(chunk.size());
      rc = deflate(&zs, flush);
      out.append(chunk.data(), chunk.size() - zs.avail_out);
    } while (zs.avail_out == 0);
    if (rc == Z_STREAM_END) break;
  }
  deflateEnd(&zs);
  return out;
}

std::string le32(std::uint32_t v) {
  std::string s(4, '\0');
  for (int i = 0; i < 4; ++i) s[i] = static_cast<char>((v >> (8 * i)) & 0xFF);
  return s;
}

// A 4-point, 1-tet .vtu whose Points array is the given base64 payload (zlib-compressed, UInt32 headers).
std::string vtuWithPoints(const std::string& pointsPayload) {
  return R"(<?xml version="1.0"?>
<VTKFile type="UnstructuredGrid" version="1.0" byte_order="LittleEndian" compressor="vtkZLibDataCompressor">
<UnstructuredGrid><Piece NumberOfPoints="4" NumberOfCells="1">
<Points><DataArray type="Float64" NumberOfComponents="3" format="binary">)" +
         pointsPayload + R"(</DataArray></Points>
<Cells><DataArray type="Int32" Name="connectivity" format="ascii">0 1 2 3</DataArray>
<DataArray type="Int32" Name="offsets" format="ascii">4</DataArray>
<DataArray type="UInt8" Name="types" format="ascii">10</DataArray></Cells>
</Piece></UnstructuredGrid></VTKFile>
)";
}

std::string zlibArray(std::uint32_t blocks, std::uint32_t blockSize, std::uint32_t lastSize, const std::string& data) {
  std::string header = le32(blocks) + le32(blockSize) + le32(lastSize);
  for (std::uint32_t b = 0; b < blocks; ++b) header += le32(b == 0 ? static_cast<std::uint32_t>(data.size()) : 0);
  return base64(header) + base64(data);
}

}  // namespace

std::vector<HugeClaim> hugeVertexClaims() {
  const std::string n = kTwo31;
  const std::string stlHeader(80, 's');
  return {
      {"claim.tet", "tet " + n + " 1\n0 0 0\n1 0 0\n0 1 0\n0 0 1\n0 1 2 3\n", n},
      {"claim_tets.tet", "tet 4 " + n + "\n0 0 0\n1 0 0\n0 1 0\n0 0 1\n0 1 2 3\n", n},
      {"claim.off", n + " 1\n0 0 0 0\n1 0 0 0\n0 1 0 0\n0 0 1 0\n0 1 2 3\n", n},
      {"claim.node", n + " 3 0 0\n0 0 0 0\n1 1 0 0\n2 0 1 0\n3 0 0 1\n", n},
      {"claim.ele", "1 4 0\n0 0 1 2 3\n", n},
      {"claim22.msh", "$MeshFormat\n2.2 0 8\n$EndMeshFormat\n$Nodes\n" + n + "\n1 0 0 0\n$EndNodes\n", n},
      {"claim41.msh", "$MeshFormat\n4.1 0 8\n$EndMeshFormat\n$Nodes\n1 " + n + " 1 " + n + "\n3 1 0 " + n + "\n1\n0 0 0\n$EndNodes\n", n},
      {"claim.vtk", "# vtk DataFile Version 3.0\nx\nASCII\nDATASET UNSTRUCTURED_GRID\nPOINTS " + n + " float\n0 0 0\n", n},
      {"claim_bin.vtk", "# vtk DataFile Version 3.0\nx\nBINARY\nDATASET UNSTRUCTURED_GRID\nPOINTS " + n + " float\n" + std::string(12, '\0'), n},
      {"claim.vtu", R"(<VTKFile type="UnstructuredGrid"><UnstructuredGrid><Piece NumberOfPoints=")" + n +
                        R"(" NumberOfCells="1"><Points><DataArray type="Float32" NumberOfComponents="3" format="ascii">0 0 0</DataArray></Points></Piece></UnstructuredGrid></VTKFile>)",
       n},
      {"claim.mesh", "MeshVersionFormatted 2\nDimension 3\nVertices\n" + n + "\n0 0 0 0\nEnd\n", n},
      {"claim.ply", "ply\nformat ascii 1.0\nelement vertex " + n + "\nproperty float x\nproperty float y\nproperty float z\nend_header\n0 0 0\n", n},
      {"claim_bin.ply", "ply\nformat binary_little_endian 1.0\nelement vertex " + n +
                            "\nproperty float x\nproperty float y\nproperty float z\nend_header\n" + std::string(12, '\0'), n},
      // A binary STL is recognised by 84 + 50 n == file size, so this one is not an STL at all.
      {"claim.stl", stlHeader + le32(0x80000000u) + std::string(50, '\0'), "unrecognised mesh format"},
      {"claim_surface.off", "OFF\n" + n + " 1 0\n0 0 0\n", n},
  };
}

std::vector<HugeClaim> vtuZlibBombs() {
  const std::string zeros = deflatedZeros(kBombBytes);
  return {
      {"bomb_honest.vtu", vtuWithPoints(zlibArray(1, kBombBytes, kBombBytes, zeros)), "refused"},
      {"bomb_lying.vtu", vtuWithPoints(zlibArray(1, 96, 96, zeros)), "refused"},
      {"bomb_blocks.vtu", vtuWithPoints(zlibArray(100000, 1u << 16, 1u << 16, "x")), "refused"},
  };
}

}  // namespace mfem::test
