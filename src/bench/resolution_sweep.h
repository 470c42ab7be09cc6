#pragma once
// The simulation-resolution sweep shared by `meshless-bench resolution` and report experiment 7
// (bench_resolution.cpp has the method): for each point count, the static error against the case's
// CalculiX reference and the cost of a simulated frame on both backends. Writes
// ctx.outdir/resolution_sweep.csv and .png, prints the Markdown table on stdout row by row and
// returns it with the rows. Needs no GL context of its own (it makes one).
#include "bench/report_common.h"

#include <cstddef>
#include <string>
#include <vector>

namespace mfem::bench {

struct SweepRow {
  std::string body;
  std::size_t vertices = 0, requested = 0, points = 0;  // requested 0: the rendered mesh's own vertices
  int substeps = 0;
  double cpuMs = 0.0, gpuMs = 0.0, mapMs = 0.0;  // per simulated frame; mapMs: the mapping pass and meter
  double errorPct = 0.0, l2 = 0.0;              // max |u| and L2 against CalculiX (NaN without one)
  double headPct = 0.0, tailPct = 0.0;          // the raptor's head and tail against its run on all vertices
  std::size_t inverted = 0;                     // folded render tets at rest under the load
};
struct ResolutionSweep {
  std::vector<SweepRow> rows;
  std::string markdown;
  std::string skipped;   // why a case was left out ("" when none was)
  bool plotted = false;  // resolution_sweep.png drawn (a cost-only sweep has no error to plot)
};
// cases: "liver", "raptor" or both (comma-separated); points: simulation-point counts, 0 = the
// rendered mesh's own; frames: timed frames per cost; costOnly: no statics (no CalculiX); noCalculix:
// the raptor's statics against its run on all vertices alone (its 24,000-point C3D10 reference skipped).
ResolutionSweep resolutionSweep(report::Context ctx, const std::vector<std::size_t>& points, const std::string& cases,
                                int frames, bool costOnly, bool noCalculix = false);

}  // namespace mfem::bench
