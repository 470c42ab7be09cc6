#pragma once
// Decoding of VTK XML DataArray payloads: base64, optional vtkZLibDataCompressor blocks, binary
// values of any VTK numeric type in either byte order.
#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

namespace mfem::mesh {

// The largest array a header may claim once inflated (and never more than zlib's ~1032:1 ratio
// allows for the compressed bytes present).
constexpr std::uint64_t kMaxInflatedBytes = std::uint64_t{1} << 30;

struct XmlArrayCodec {
  std::string file;       // for messages
  std::size_t line = 0;   // line of the DataArray element
  bool bigEndian = false; // VTKFile byte_order
  bool header64 = false;  // VTKFile header_type="UInt64"
  bool zlib = false;      // VTKFile compressor="vtkZLibDataCompressor"
  std::uint64_t maxBytes = kMaxInflatedBytes;  // most decoded bytes the caller's counts allow
};

// Standard base64 (whitespace ignored, '=' padding); throws MeshError on any other character.
std::string decodeBase64(std::string_view text, const std::string& file, std::size_t line);

// The raw bytes of a format="binary" DataArray (header removed, blocks inflated and size-checked).
std::string decodeBinaryArray(std::string_view text, const XmlArrayCodec& codec);

// Bytes holding values of VTK type `type` (Int8..UInt64, Float32, Float64) as doubles.
std::vector<double> binaryValues(std::string_view bytes, std::string_view type, const XmlArrayCodec& codec);

}  // namespace mfem::mesh
