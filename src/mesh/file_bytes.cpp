#include "file_bytes.h"

#include "text_scanner.h"

#include <fstream>
#include <system_error>

namespace mfem::mesh {

std::string readFileBytes(const std::filesystem::path& file) {
  const std::string name = file.string();
  std::error_code ec;
  if (!std::filesystem::is_regular_file(file, ec)) throwAt(name, 0, "no such file (or not a regular file)");
  const std::uintmax_t size = std::filesystem::file_size(file, ec);
  if (ec) throwAt(name, 0, "cannot read the file size: " + ec.message());
  if (size > kMaxFileBytes)
    throwAt(name, 0, "file is " + std::to_string(size) + " bytes, more than the " + std::to_string(kMaxFileBytes) +
                         " bytes this loader accepts");
  std::ifstream in(file, std::ios::binary);
  if (!in) throwAt(name, 0, "cannot open the file");
  std::string bytes(static_cast<std::size_t>(size), '\0');
  in.read(bytes.data(), static_cast<std::streamsize>(size));
  if (static_cast<std::uintmax_t>(in.gcount()) != size) throwAt(name, 0, "could not read the whole file");
  return bytes;
}

void ByteReader::need(std::size_t n) const {
  if (n > remaining())
    throwAt(file_, line_, "unexpected end of binary data (needed " + std::to_string(n) + " bytes, " +
                              std::to_string(remaining()) + " left): truncated file or wrong count");
}

}  // namespace mfem::mesh
