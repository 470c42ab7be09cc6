// Experiment 7: the simulation-resolution knob (scene key simulation.points): static error against
// CalculiX and ms per simulated frame per point count, on the liver and the raptor
// (resolution_sweep.h; `meshless-bench resolution` prints the same table).
#include "bench/report_experiments.h"
#include "bench/resolution_sweep.h"

#include <algorithm>
#include <cmath>
#include <map>
#include <sstream>

namespace mfem::bench::report {

std::string simulationResolution(const Context& ctx) {
  const std::vector<std::size_t> points =
      ctx.quick ? std::vector<std::size_t>{0, 600} : std::vector<std::size_t>{0, 500, 1000, 2000, 4000, 8000};
  const std::string cases = ctx.quick ? "liver" : "liver,raptor";
  progress(ctx, "exp7 resolution sweep");
  const ResolutionSweep sweep = resolutionSweep(ctx, points, cases, ctx.quick ? 3 : 10, ctx.quick);
  std::ostringstream md;
  md << "## 7. Simulation resolution\n\n"
     << "The scene key `simulation.points` simulates about N points made from the body's boundary (TetGen inside it, "
        "no surface Steiner points, above the vertex count; a clustered subset of its vertices, "
        "Delaunay-tetrahedralised and carved, below it) while the viewer renders the loaded mesh, which follows through "
        "fixed barycentric weights (`docs/DESIGN.md` section 6). Statics: StVK, the default stabilisation, support 2, "
        "damped to rest. The liver is compared with the refined CalculiX C3D10 reference of section 6 at its surface "
        "vertices; the raptor (under gravity on its clamped feet, E = 1 GPa: 16 m long, it has no static shape at the "
        "shipped 10 kPa, and at 10 MPa CalculiX NLGEOM cuts its first increment to 1/64) with CalculiX C3D10 on its "
        "own mesh and with its run on all its vertices at the head and the tail tip. Cost: ms per simulated frame of "
        "the shipped scene (liver.json, neo-Hookean; raptor.json with gravity on), the CPU reference on all threads "
        "and the GPU solver on the GL the stamp names, including the mapping pass; 'mapping ms' is the mapping pass "
        "and the folded meter alone."
     << (ctx.quick ? " --quick: the liver's cost alone at two counts." : "") << " Data: `resolution_sweep.csv` (also "
     << "read by the viewer's Simulation panel from `data/resolution_sweep.csv`).\n\n"
     << sweep.markdown << "\n";
  if (sweep.plotted)
    md << "![Static error against CPU ms per frame, one marker per simulation-point count](resolution_sweep.png)\n\n";
  if (!sweep.skipped.empty()) md << "*" << sweep.skipped << ".*\n\n";
  std::map<std::string, const SweepRow*> full;
  for (const SweepRow& r : sweep.rows)
    if (r.requested == 0) full[r.body] = &r;
  for (const auto& [body, all] : full) {
    md << "- " << body << " (" << all->points << " points as loaded";
    if (std::isfinite(all->errorPct)) md << ": max |u| " << signedPercent(all->errorPct) << ", L2 " << fixed(all->l2, 3);
    md << "):";
    double mapShare = 0.0;
    for (const SweepRow& r : sweep.rows) {
      if (r.body != body || r.requested == 0) continue;
      md << " " << r.points << " points";
      if (std::isfinite(r.errorPct)) md << " " << signedPercent(r.errorPct) << " (L2 " << fixed(r.l2, 3) << ")";
      if (std::isfinite(r.headPct)) md << ", head " << signedPercent(r.headPct) << ", tail " << signedPercent(r.tailPct) << " vs all";
      md << " at " << fixed(r.cpuMs / all->cpuMs, 2) << "x / " << fixed(r.gpuMs / all->gpuMs, 2) << "x the CPU / GPU ms;";
      if (r.gpuMs > 0.0) mapShare = std::max(mapShare, r.mapMs / r.gpuMs);
    }
    md << " the mapping pass and meter take at most " << fixed(100.0 * mapShare, 1) << " % of a GPU frame.\n";
  }
  md << "\n";
  return md.str();
}

}  // namespace mfem::bench::report
