#pragma once
// The experiments of `meshless-bench report`. Each writes its CSV files and PNG plots into
// ctx.outdir, prints progress on stderr and returns its REPORT.md section (Markdown, starting with
// a "## " heading). They throw on a missing dataset or an unwritable file.
#include "bench/report_common.h"

#include <string>

namespace mfem::bench::report {

std::string staticAccuracy(const Context& ctx);   // 1. static cantilever sag vs CalculiX
std::string errorVsCost(const Context& ctx);      // 2. tip trajectory error against wall time
std::string stabilityMap(const Context& ctx);     // 3. largest stable dt over E x nu, auto substeps
std::string stabilityOnMeshes(const Context& ctx); // 3b. the automatic dt against the truth on real meshes
std::string extremeCases(const Context& ctx);     // 4. drag, drop, compression, inversion, stiff
std::string framesAndScaling(const Context& ctx); // 5. the paper's Table 1 / Figure 7 counterparts
std::string organStatics(const Context& ctx);     // 6. organ statics vs refined CalculiX C3D10 NLGEOM
std::string simulationResolution(const Context& ctx);  // 7. static error and cost per simulation-point count
std::string frameCost(const Context& ctx);        // 8. substeps against the limit, stabilisation cost, a user's frame

}  // namespace mfem::bench::report
