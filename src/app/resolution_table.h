#pragma once
// What the Simulation panel says beside its simulation-points control: the static error measured
// at nearby point counts by `meshless-bench resolution OUT` (OUT/resolution_sweep.csv, committed as
// data/resolution_sweep.csv; docs/report/REPORT.md section 7), so the user reads the knob's trade
// where they turn it. The bench's plot of the sweep reads the same rows.
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

namespace mfem::app {

struct ResolutionRow {
  std::string body;       // "liver", "raptor"
  std::size_t points = 0; // simulation points
  double errorPct = 0.0;  // max |u| against CalculiX C3D10, or (no C3D10 reference) the head's against all vertices
  bool againstCalculix = true;  // which of the two errorPct is
  double cpuMs = 0.0, gpuMs = 0.0;
};

// The sweep's rows with an error (columns case, .., points (4th), .., cpu and gpu ms (6th, 7th), ..,
// max_u_error_pct (9th), l2, head_vs_all_pct (11th), ...); an absent file gives none. Throws
// std::runtime_error "file:line: reason" on a malformed row.
std::vector<ResolutionRow> loadResolutionTable(const std::filesystem::path& csv);
// The row of `body` whose point count is nearest `points` (by ratio), if the table has that body.
std::optional<ResolutionRow> nearestRow(const std::vector<ResolutionRow>& rows, const std::string& body, std::size_t points);

}  // namespace mfem::app
