#include "app/resolution_table.h"

#include <cmath>
#include <fstream>
#include <sstream>
#include <stdexcept>

namespace mfem::app {

std::vector<ResolutionRow> loadResolutionTable(const std::filesystem::path& csv) {
  std::vector<ResolutionRow> rows;
  std::ifstream in(csv);
  if (!in) return rows;
  std::string line;
  std::getline(in, line);  // header: case,render_vertices,requested,points,substeps,cpu_ms_per_frame,gpu_ms_per_frame,gpu_map_ms,max_u_error_pct,...
  for (std::size_t number = 2; std::getline(in, line); ++number) {
    if (line.empty()) continue;
    std::vector<std::string> f;
    std::stringstream cells(line);
    for (std::string cell; std::getline(cells, cell, ',');) f.push_back(cell);
    try {
      if (f.size() < 9) throw std::invalid_argument("fewer than 9 columns");
      ResolutionRow r;
      r.body = f[0];
      r.points = std::size_t(std::stoul(f[3]));
      r.cpuMs = std::stod(f[5]);
      r.gpuMs = std::stod(f[6]);
      r.errorPct = std::stod(f[8]);
      if (!std::isfinite(r.errorPct) && f.size() > 10) {  // no C3D10 reference: the head against all vertices
        r.errorPct = std::stod(f[10]);
        r.againstCalculix = false;
      }
      if (std::isfinite(r.errorPct)) rows.push_back(r);
    } catch (const std::exception& e) {
      throw std::runtime_error(csv.string() + ":" + std::to_string(number) + ": " + e.what());
    }
  }
  return rows;
}

std::optional<ResolutionRow> nearestRow(const std::vector<ResolutionRow>& rows, const std::string& body, std::size_t points) {
  std::optional<ResolutionRow> best;
  for (const ResolutionRow& r : rows) {
    if (r.body != body || r.points == 0 || points == 0) continue;
    const double off = std::abs(std::log(double(r.points) / double(points)));
    if (!best || off < std::abs(std::log(double(best->points) / double(points)))) best = r;
  }
  return best;
}

}  // namespace mfem::app
