#include "read_as.h"

#include "readers.h"

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <stdexcept>
#include <unistd.h>

namespace mfem::fuzz {
namespace {

constexpr std::string_view kEleSeparator = "\n%%ele\n";
constexpr const char* kName = "fuzz-input";  // the file name readers put in messages

// A folder of its own for the TetGen pair, removed when the process ends.
class PairDir {
 public:
  PairDir() {
    std::string templ = (std::filesystem::temp_directory_path() / "mfem_fuzz_tetgen_XXXXXX").string();
    if (!mkdtemp(templ.data())) throw std::runtime_error("mkdtemp failed");
    dir_ = templ;
  }
  ~PairDir() {
    std::error_code ec;
    std::filesystem::remove_all(dir_, ec);
  }
  PairDir(const PairDir&) = delete;
  PairDir& operator=(const PairDir&) = delete;
  std::filesystem::path write(const std::string& name, std::string_view bytes) const {
    const auto p = dir_ / name;
    std::ofstream(p, std::ios::binary | std::ios::trunc).write(bytes.data(), static_cast<std::streamsize>(bytes.size()));
    return p;
  }

 private:
  std::filesystem::path dir_;
};

void readTetGenPair(std::string_view bytes) {
  static const PairDir dir;
  const std::size_t cut = bytes.find(kEleSeparator);
  const std::string_view node = bytes.substr(0, cut == std::string_view::npos ? cut : cut + 1);  // keeps its '\n'
  const std::string_view ele = cut == std::string_view::npos ? std::string_view{} : bytes.substr(cut + kEleSeparator.size());
  dir.write("fuzz.node", node);
  mesh::finishMesh(mesh::readTetGen(dir.write("fuzz.ele", ele)));
}

}  // namespace

const std::vector<std::string>& readerNames() {
  static const std::vector<std::string> names = {"tet", "hapt_off", "tetgen", "gmsh", "vtk_legacy", "vtu",
                                                 "medit", "obj", "off_surface", "stl", "ply"};
  return names;
}

void readAs(std::string_view reader, std::string_view bytes) {
  using namespace mesh;
  const std::string file = kName;
  if (reader == "tet") finishMesh(readQuartetTet(bytes, file));
  else if (reader == "hapt_off") finishMesh(readHaptOff(bytes, file));
  else if (reader == "tetgen") readTetGenPair(bytes);
  else if (reader == "gmsh") finishMesh(readGmsh(bytes, file));
  else if (reader == "vtk_legacy") finishMesh(readVtkLegacy(bytes, file));
  else if (reader == "vtu") finishMesh(readVtu(bytes, file));
  else if (reader == "medit") finishMesh(readMedit(bytes, file));
  else if (reader == "obj") readObj(bytes, file);
  else if (reader == "off_surface") readOffSurface(bytes, file);
  else if (reader == "stl") readStl(bytes, file);
  else if (reader == "ply") readPly(bytes, file);
  else throw std::invalid_argument("unknown reader '" + std::string(reader) + "'");
}

}  // namespace mfem::fuzz
