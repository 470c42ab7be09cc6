#include "vtk_cells.h"

#include "text_scanner.h"

namespace mfem::mesh {

void appendVtkTets(RawMesh& m, const std::vector<std::int64_t>& connectivity, const std::vector<std::int64_t>& begin,
                   const std::vector<std::int64_t>& types, const std::vector<std::size_t>& lines, std::size_t fallbackLine) {
  if (begin.size() != types.size() + 1)
    throwAt(m.file, fallbackLine, "the file has " + std::to_string(begin.empty() ? 0 : begin.size() - 1) +
                                      " cells but " + std::to_string(types.size()) + " cell types");
  const auto n = static_cast<std::int64_t>(connectivity.size());
  for (std::size_t c = 0; c < types.size(); ++c) {
    const std::int64_t b = begin[c], e = begin[c + 1];
    if (b < 0 || e < b || e > n) throwAt(m.file, fallbackLine, "cell " + std::to_string(c) + " has offsets outside the connectivity array");
    const std::size_t line = static_cast<std::size_t>(b) < lines.size() ? lines[static_cast<std::size_t>(b)] : fallbackLine;
    if (types[c] != kVtkTetra && types[c] != kVtkQuadraticTetra) {
      ++m.report.skippedElements;
      continue;
    }
    const std::int64_t want = types[c] == kVtkTetra ? 4 : 10;
    if (e - b != want)
      throwAt(m.file, line, "cell " + std::to_string(c) + " of type " + std::to_string(types[c]) + " has " +
                                std::to_string(e - b) + " point ids, expected " + std::to_string(want));
    const auto* p = connectivity.data() + b;
    addTet(m, {p[0], p[1], p[2], p[3]}, line);
    if (want == 10) ++m.report.reducedQuadraticTets;
  }
}

}  // namespace mfem::mesh
