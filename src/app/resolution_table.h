#pragma once
// What the Simulation panel says beside its simulation-points control: the static error measured
// at nearby point counts by `meshless-bench resolution OUT` (OUT/resolution_sweep.csv, committed as
// data/resolution_sweep.csv; docs/report/REPORT.md section 7), so the user reads the knob's trade
// where they turn it.
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

namespace mfem::app {

struct ResolutionRow {
  std::string body;       // "liver", "raptor"
  std::size_t points = 0; // simulation points
  double errorPct = 0.0;  // max |u| against the body's reference (C3D10 for the liver, all vertices for the raptor)
  double cpuMs = 0.0, gpuMs = 0.0;
};

// The sweep's rows; an absent file gives none. Throws std::runtime_error "file:line: reason" on a
// malformed row.
std::vector<ResolutionRow> loadResolutionTable(const std::filesystem::path& csv);
// The row of `body` whose point count is nearest `points` (by ratio), if the table has that body.
std::optional<ResolutionRow> nearestRow(const std::vector<ResolutionRow>& rows, const std::string& body, std::size_t points);

}  // namespace mfem::app
