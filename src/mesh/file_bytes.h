#pragma once
// Whole-file reading and bounds-checked binary decoding shared by the readers.
#include <bit>
#include <cstdint>
#include <cstring>
#include <filesystem>
#include <string>
#include <string_view>

namespace mfem::mesh {

constexpr std::uintmax_t kMaxFileBytes = std::uintmax_t{1} << 30;  // 1 GiB: larger files are refused

// The file's bytes; throws MeshError("file:0: ...") when it cannot be read or exceeds kMaxFileBytes.
std::string readFileBytes(const std::filesystem::path& file);

// Reads fixed-size little/big-endian values from bytes [pos, end); every read is bounds-checked and
// throws MeshError("file:line: unexpected end of binary data ...") past the end.
class ByteReader {
 public:
  ByteReader(std::string_view bytes, std::string file, std::size_t line, bool bigEndian)
      : bytes_(bytes), file_(std::move(file)), line_(line), big_(bigEndian) {}

  template <class T>
  T read() {
    need(sizeof(T));
    unsigned char b[sizeof(T)];
    std::memcpy(b, bytes_.data() + pos_, sizeof(T));
    pos_ += sizeof(T);
    if (big_ != (std::endian::native == std::endian::big))
      for (std::size_t i = 0; i < sizeof(T) / 2; ++i) std::swap(b[i], b[sizeof(T) - 1 - i]);
    T v;
    std::memcpy(&v, b, sizeof(T));
    return v;
  }
  void skip(std::size_t n) {
    need(n);
    pos_ += n;
  }
  void need(std::size_t n) const;
  std::size_t pos() const { return pos_; }
  std::size_t remaining() const { return bytes_.size() - pos_; }
  void setLine(std::size_t line) { line_ = line; }

 private:
  std::string_view bytes_;
  std::string file_;
  std::size_t line_;
  bool big_;
  std::size_t pos_ = 0;
};

}  // namespace mfem::mesh
