#include "vtk_xml_data.h"

#include "file_bytes.h"
#include "text_scanner.h"

#include <zlib.h>

namespace mfem::mesh {
namespace {

int base64Value(char c) {
  if (c >= 'A' && c <= 'Z') return c - 'A';
  if (c >= 'a' && c <= 'z') return c - 'a' + 26;
  if (c >= '0' && c <= '9') return c - '0' + 52;
  if (c == '+') return 62;
  if (c == '/') return 63;
  return -1;
}

std::string stripSpace(std::string_view t) {
  std::string s;
  s.reserve(t.size());
  for (char c : t)
    if (c != ' ' && c != '\n' && c != '\r' && c != '\t') s.push_back(c);
  return s;
}

// RAII z_stream for inflating one block.
struct Inflater {
  z_stream zs{};
  Inflater() {
    if (inflateInit(&zs) != Z_OK) throw MeshError("zlib inflateInit failed");
  }
  ~Inflater() { inflateEnd(&zs); }
  Inflater(const Inflater&) = delete;
  Inflater& operator=(const Inflater&) = delete;
};

void inflateBlock(std::string_view in, char* out, std::size_t outSize, const XmlArrayCodec& c) {
  Inflater z;
  z.zs.next_in = reinterpret_cast<Bytef*>(const_cast<char*>(in.data()));
  z.zs.avail_in = static_cast<uInt>(in.size());
  z.zs.next_out = reinterpret_cast<Bytef*>(out);
  z.zs.avail_out = static_cast<uInt>(outSize);
  const int rc = inflate(&z.zs, Z_FINISH);
  if (rc == Z_BUF_ERROR && z.zs.avail_out == 0)
    throwAt(c.file, c.line, "a zlib block inflates beyond the " + std::to_string(outSize) + " bytes its header says (refused)");
  if (rc != Z_STREAM_END || z.zs.avail_out != 0)
    throwAt(c.file, c.line, "corrupt zlib block (" + std::string(z.zs.msg ? z.zs.msg : "size mismatch") + ")");
}

std::uint64_t headerValue(const std::string& bytes, std::size_t i, const XmlArrayCodec& c) {
  ByteReader br(std::string_view(bytes).substr(std::min(bytes.size(), i * (c.header64 ? 8 : 4))), c.file, c.line, c.bigEndian);
  return c.header64 ? br.read<std::uint64_t>() : br.read<std::uint32_t>();
}

std::size_t base64Chars(std::uint64_t bytes) { return static_cast<std::size_t>((bytes + 2) / 3 * 4); }

std::string decodeCompressed(const std::string& s, const XmlArrayCodec& c) {
  const std::size_t hs = c.header64 ? 8 : 4;
  const std::uint64_t blocks = headerValue(decodeBase64(std::string_view(s).substr(0, base64Chars(hs)), c.file, c.line), 0, c);
  if (blocks > s.size()) throwAt(c.file, c.line, "compressed array header claims " + std::to_string(blocks) + " blocks");
  const std::size_t hChars = base64Chars(hs * (3 + blocks));
  if (hChars > s.size()) throwAt(c.file, c.line, "compressed array header is truncated");
  const std::string header = decodeBase64(std::string_view(s).substr(0, hChars), c.file, c.line);
  const std::string data = decodeBase64(std::string_view(s).substr(hChars), c.file, c.line);
  const std::uint64_t blockSize = headerValue(header, 1, c), lastSize = headerValue(header, 2, c);
  const std::uint64_t total = blocks == 0 ? 0 : (blocks - 1) * blockSize + (lastSize == 0 ? blockSize : lastSize);
  constexpr std::uint64_t kZlibMaxRatio = 1032;  // deflate cannot compress better than this
  if (blockSize > kMaxInflatedBytes || total > kMaxInflatedBytes || total > kZlibMaxRatio * data.size() + 1024)
    throwAt(c.file, c.line, "compressed array claims " + std::to_string(total) + " inflated bytes from " +
                                std::to_string(data.size()) + " compressed ones (zlib bomb or corrupt header; refused)");
  if (total > c.maxBytes)
    throwAt(c.file, c.line, "compressed array claims " + std::to_string(total) + " inflated bytes, more than the " +
                                std::to_string(c.maxBytes) + " its element counts allow (zlib bomb or corrupt header; refused)");
  std::string out(static_cast<std::size_t>(total), '\0');
  std::uint64_t in = 0, at = 0;
  for (std::uint64_t b = 0; b < blocks; ++b) {
    const std::uint64_t csize = headerValue(header, 3 + b, c);
    const std::uint64_t usize = b + 1 == blocks && lastSize != 0 ? lastSize : blockSize;
    if (csize > data.size() - in) throwAt(c.file, c.line, "compressed block runs past the data (truncated)");
    inflateBlock(std::string_view(data).substr(in, csize), out.data() + at, usize, c);
    in += csize;
    at += usize;
  }
  return out;
}

}  // namespace

std::string decodeBase64(std::string_view text, const std::string& file, std::size_t line) {
  std::string out;
  out.reserve(text.size() / 4 * 3);
  std::uint32_t acc = 0;
  int bits = 0;
  bool padding = false;
  for (char ch : text) {
    if (ch == ' ' || ch == '\n' || ch == '\r' || ch == '\t') continue;
    if (ch == '=') {
      padding = true;
      continue;
    }
    const int v = base64Value(ch);
    if (v < 0 || padding) throwAt(file, line, "invalid base64 data");
    acc = (acc << 6) | static_cast<std::uint32_t>(v);
    bits += 6;
    if (bits >= 8) {
      bits -= 8;
      out.push_back(static_cast<char>((acc >> bits) & 0xFFu));
    }
  }
  return out;
}

std::string decodeBinaryArray(std::string_view text, const XmlArrayCodec& c) {
  const std::string s = stripSpace(text);
  if (c.zlib) return decodeCompressed(s, c);
  const std::size_t hs = c.header64 ? 8 : 4;
  // Header and data may be base64-encoded separately (VTK) or together (other writers).
  const std::string header = decodeBase64(std::string_view(s).substr(0, base64Chars(hs)), c.file, c.line);
  const std::uint64_t n = headerValue(header, 0, c);
  std::string data = decodeBase64(std::string_view(s).substr(std::min(s.size(), base64Chars(hs))), c.file, c.line);
  if (data.size() >= n && data.size() - n < 3) return data.substr(0, static_cast<std::size_t>(n));
  std::string joint = decodeBase64(s, c.file, c.line);
  if (joint.size() >= hs + n && joint.size() - hs - n < 3) return joint.substr(hs, static_cast<std::size_t>(n));
  throwAt(c.file, c.line, "binary array header says " + std::to_string(n) + " bytes but the data holds " + std::to_string(data.size()));
}

std::vector<double> binaryValues(std::string_view bytes, std::string_view type, const XmlArrayCodec& c) {
  ByteReader br(bytes, c.file, c.line, c.bigEndian);
  const std::size_t size = type.ends_with("8") ? 1 : type.ends_with("16") ? 2 : type.ends_with("32") ? 4 : 8;
  if (bytes.size() % size != 0) throwAt(c.file, c.line, "array byte length is not a multiple of its " + std::string(type) + " size");
  std::vector<double> out(bytes.size() / size);
  for (auto& v : out) {
    if (type == "Float32") v = br.read<float>();
    else if (type == "Float64") v = br.read<double>();
    else if (type == "Int8") v = br.read<std::int8_t>();
    else if (type == "UInt8") v = br.read<std::uint8_t>();
    else if (type == "Int16") v = br.read<std::int16_t>();
    else if (type == "UInt16") v = br.read<std::uint16_t>();
    else if (type == "Int32") v = br.read<std::int32_t>();
    else if (type == "UInt32") v = br.read<std::uint32_t>();
    else if (type == "Int64") v = static_cast<double>(br.read<std::int64_t>());
    else if (type == "UInt64") v = static_cast<double>(br.read<std::uint64_t>());
    else throwAt(c.file, c.line, "unknown DataArray type '" + std::string(type.substr(0, 40)) + "'");
  }
  return out;
}

}  // namespace mfem::mesh
