// Experiment 8: what a frame costs against what it must. The automatic substeps against the smallest
// stable fixed count per shipped scene and backend, the tet stabilisation's cost per substep, and,
// with --baseline PROGRAM, the liver as a user times it against another build (frame_cost.h; the
// `substeps` and `stabilization` subcommands print the same tables).
#include "bench/frame_cost.h"
#include "bench/report_experiments.h"
#include "gl/headless_context.h"

#include <algorithm>
#include <cmath>
#include <sstream>

namespace mfem::bench::report {
namespace {

std::string range(double lo, double hi, int decimals) {
  return fixed(lo, decimals) == fixed(hi, decimals) ? fixed(lo, decimals) : fixed(lo, decimals) + "-" + fixed(hi, decimals);
}

}  // namespace

std::string frameCost(const Context& ctx) {
  const std::vector<std::string> scenes =
      ctx.quick ? std::vector<std::string>{"beam"} : std::vector<std::string>{"liver", "spx-drop", "beam", "raptor"};
  const int frames = ctx.quick ? 30 : 120, size = ctx.quick ? 128 : 1024, repeats = ctx.quick ? 1 : 3;
  std::ostringstream md;
  md << "## 8. Frame cost\n\n";
  gl::HeadlessContext context(64, 64);
  progress(ctx, "exp8 substeps");
  const SubstepTable substeps = substepRows(scenes, {"cpu", "gpu"}, frames, size);
  md << "The automatic substep rule scales the rest omega_max^2 by the state's stiffening R: each point's own "
        "stretchStiffening applied to its own Gershgorin rows of the spectrum (`src/sim/core/stiffness_rows.h`, "
        "`docs/DESIGN.md` section 2). Each scene runs as shipped for "
     << frames << " frames (its own motion), then " << frames / 2
     << " frames of a scripted drag (the free point farthest from the clamp, or the highest point of a body "
        "without one, pulled up by 15 % of the body's diagonal). The automatic columns count the substeps each "
        "frame ran (on the CPU its in-frame re-splits included; the GPU's substep clock never runs more than the "
        "plan). \"Smallest stable fixed\" is the fewest fixed "
        "substeps that stay stable undamped through the same script (no watchdog event, finite state), bisected "
        "between 1 and the largest automatic count (searched above it, doubling, when that count is not stable "
        "fixed: the automatic run then leans on its in-frame guard): the ratio automatic / limit is what the rule "
        "keeps in reserve (1 would be no margin). The state columns (CPU rows) take, every 5th frame of the automatic run, the state's "
        "own omega_max^2 (Lanczos about the current positions, `core::estimateSpectrum`) over the rest one, and the "
        "count a plan at it would run with the same margin: how much of the reserve is the bound R's slack rather "
        "than the state. HAPT is the volume draw of the rest mesh at "
     << size << "^2. `meshless-bench substeps` prints the same table.\n\n"
     << substeps.markdown << "\n";
  for (const SubstepRow& r : substeps.rows) {
    if (r.backend != "cpu") continue;
    md << "- " << r.scene << ": at most " << std::max(r.motionMost, r.dragMost) << " substeps a frame (mean "
       << fixed(r.motionMean, 1) << " in its motion, " << fixed(r.dragMean, 1) << " under the drag)";
    if (r.limit > 0) md << " against a limit of " << r.limit << ": " << fixed(r.ratio(), 2) << "x";
    else md << "; the automatic count itself was not stable undamped";
    if (!std::isnan(r.stateRise))
      md << "; the state's own omega_max^2 at most " << fixed(r.stateRise, 3) << "x the rest value, where a plan would run at most "
         << r.stateMost << (r.limit > 0 ? " (" + fixed(double(r.stateMost) / r.limit, 2) + "x)" : std::string());
    for (const SubstepRow& g : substeps.rows)
      if (g.scene == r.scene && g.backend == "gpu")
        md << " (GPU path: at most " << std::max(g.motionMost, g.dragMost)
           << (g.limit > 0 ? ", limit " + std::to_string(g.limit) : std::string()) << ")";
    md << ".\n";
  }

  progress(ctx, "exp8 stabilization");
  const StabilizationTable stab = stabilizationRows(scenes, repeats);
  md << "\n### The tet stabilisation's cost per substep\n\n"
        "ms per substep at c = 0 and at each scene's own c, the CPU reference on all threads and the GPU solver "
        "(wall clock, glFinish after each batch), each the fastest of "
     << repeats
     << " interleaved batches (`meshless-bench stabilization`). The stabilisation runs in pair form: one sweep "
        "(CPU) or one pass (GPU, STABILIZE) over each point's tet pairs between STRAIN and FORCE (`docs/DESIGN.md` "
        "sections 2-3).\n\n"
     << stab.markdown << "\n";
  if (!stab.rows.empty()) {
    double cpuLo = INFINITY, cpuHi = 0.0, gpuLo = INFINITY, gpuHi = 0.0, tet = 0.0, mls = 0.0;
    std::string cpuWorst, gpuWorst;
    for (const StabilizationRow& r : stab.rows) {
      if (r.cpuStabilized / r.cpuPlain > cpuHi) cpuWorst = r.scene;
      if (r.gpuStabilized / r.gpuPlain > gpuHi) gpuWorst = r.scene;
      cpuLo = std::min(cpuLo, r.cpuStabilized / r.cpuPlain), cpuHi = std::max(cpuHi, r.cpuStabilized / r.cpuPlain);
      gpuLo = std::min(gpuLo, r.gpuStabilized / r.gpuPlain), gpuHi = std::max(gpuHi, r.gpuStabilized / r.gpuPlain);
      tet += r.tetPairsPerPoint / double(stab.rows.size());
      mls += r.mlsPairsPerPoint / double(stab.rows.size());
    }
    md << "A stabilised substep costs " << range(cpuLo, cpuHi, 2) << "x the plain one on the CPU and "
       << range(gpuLo, gpuHi, 2) << "x on the GPU path. STABILIZE visits " << fixed(tet, 1)
       << " tet pairs per point on average, reading each one's STRAIN record (F with u in its w components, three texels), where STRAIN and FORCE visit "
       << fixed(mls, 1)
       << " MLS pairs per point each: the pass's share of the work is set by that ratio. The dearest: " << cpuWorst
       << " on the CPU (" << fixed(cpuHi, 2) << "x), " << gpuWorst << " on the GPU path (" << fixed(gpuHi, 2)
       << "x).\n";
  }
  if (!ctx.baseline.empty()) {
    progress(ctx, "exp8 headline against " + ctx.baseline.string());
    const HeadlineTable h = headlineRows(ctx.baseline, thisBuildsViewer(), repeats);
    md << "\n### The liver as a user times it\n\n`meshless-fem --headless --frames 120` (the default scene, "
          "`data/scenes/liver.json` of each build's own tree), wall seconds including start-up, the fastest of "
       << repeats << " interleaved runs of a baseline build (`" << ctx.baseline.string()
       << "`) and this build, on this machine in the same run.\n\n"
       << h.markdown << "\n";
    for (const HeadlineRow& r : h.rows)
      md << "- " << r.backend << ": " << fixed(r.baselineSeconds, 2) << " s -> " << fixed(r.seconds, 2) << " s ("
         << fixed(r.seconds / r.baselineSeconds, 2) << "x).\n";
  }
  md << "\n";
  return md.str();
}

}  // namespace mfem::bench::report
