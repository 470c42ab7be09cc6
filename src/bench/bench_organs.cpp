// meshless-bench organs OUTDIR [--c c1,c2,...] [--cases substring] [--points n1,n2,...] [--quick] [--beams b20,...]
//                      [--consistent] [--support H]: the organ cases of
// report experiment 6 (organ_cases.h) against their refined CalculiX references: for each case the
// native mesh's linear C3D4 tets and the meshless CPU reference at each stabilisation c, max |u|
// and L2 error over the shared vertices. A table on stdout; references cached in OUTDIR/calculix.
// --consistent: the meshless rows run the consistent integration (settings.integration); --support H
// their support factor (settings.support, default 2).
#include "bench/calculix.h"
#include "bench/organ_cases.h"
#include "bench/registry.h"
#include "bench/report_runs.h"
#include "sim/cpu/cpu_solver.h"

#include <cstdio>

namespace mfem::bench {
namespace {

// The meshless rows' method suffix for the integration and the support they ran (support 0: the
// default, no suffix).
std::string methodSuffix(sim::Integration integration, double support) {
  return std::string(integration == sim::Integration::Consistent ? ", consistent" : "") +
         (support > 0.0 ? ", h = " + report::num(support) : std::string());
}

// --beams: the REFERENCE.md cantilevers (normal kernel, h = 2, damped to rest as in report
// experiment 1) at each c, tip sag against CalculiX's brick answer, instead of the organs.
int beamRows(const std::vector<std::string>& names, const std::vector<double>& cs, sim::Integration integration,
             double support) {
  std::printf("| beam | points | method | tip sag mm | vs CalculiX | wall s |\n|---|---:|---|---:|---:|---:|\n");
  for (const std::string& name : names) {
    const report::Beam beam = report::loadBeam(name);
    for (double k : cs) {
      sim::Settings s = report::beamSettleSettings(beam, sim::Kernel::Normal, support > 0.0 ? support : 2.0);
      s.material.stabilization = k;
      s.integration = integration;
      sim::cpu::CpuSolver solver(beam.mesh, s, 0);
      const report::Settled r = report::settleMeshless(solver, beam.tip, report::kBeamRestTolerance, report::kBeamMaxSettleTime);
      const double sag = -1e3 * r.u.z;
      std::printf("| %s | %zu | meshless c = %g%s%s | %.3f | %+.2f %% | %.1f |\n", name.c_str(), beam.mesh.position.size(), k,
                  methodSuffix(integration, support).c_str(), r.converged ? "" : " (not settled)", sag,
                  100 * (sag - beam.calculixSagMm) / beam.calculixSagMm, r.wallS);
      std::fflush(stdout);
    }
  }
  return 0;
}

int benchOrgans(const std::vector<std::string>& args) {
  if (args.empty() || args[0].empty() || args[0].rfind("-", 0) == 0) {  // no OUTDIR, or an option where it belongs ("--help")
    std::fprintf(stderr, "usage: meshless-bench organs OUTDIR [--c c1,c2] [--cases SUBSTRING] [--points n1,n2] [--quick] [--refs-only] [--beams b20,b40] [--consistent] [--support H]\n");
    return 2;
  }
  report::Context ctx;
  ctx.outdir = args[0];
  std::vector<double> cs{0.0, sim::Material{}.stabilization};
  std::string filter;
  std::vector<double> points{0.0};  // simulation points: 0 = the native vertices
  std::vector<std::string> beams;
  sim::Integration integration = sim::Integration::Nodal;
  double support = 0.0;  // 0: each case's own (the default 2)
  for (std::size_t a = 1; a < args.size(); ++a) {
    if (args[a] == "--c" && a + 1 < args.size()) cs = report::numberList(args[++a]);
    else if (args[a] == "--cases" && a + 1 < args.size()) filter = args[++a];
    else if (args[a] == "--points" && a + 1 < args.size()) points = report::numberList(args[++a]);
    else if (args[a] == "--quick") ctx.quick = true;
    else if (args[a] == "--refs-only") cs.clear();
    else if (args[a] == "--beams" && a + 1 < args.size()) beams = report::splitCommas(args[++a]);
    else if (args[a] == "--consistent") integration = sim::Integration::Consistent;
    else if (args[a] == "--support" && a + 1 < args.size()) support = std::atof(args[++a].c_str());
    else {
      std::fprintf(stderr, "meshless-bench organs: unknown option %s\n", args[a].c_str());
      return 2;
    }
  }
  if (!beams.empty()) return beamRows(beams, cs, integration, support);
  std::printf("| case | points | method | max|u| mm | vs ref | L2 | inverted | wall s |\n|---|---:|---|---:|---:|---:|---:|---:|\n");
  for (const report::OrganCase& c : report::organCases(ctx)) {
    if (!filter.empty() && c.name.find(filter) == std::string::npos) continue;
    const std::optional<report::OrganReference> ref = report::organReference(ctx, c);
    if (!ref->solved) {
      std::fprintf(stderr, "ccx not installed: no reference\n");
      return 1;
    }
    const auto row = [&](const std::string& method, const std::vector<glm::dvec3>& u, std::size_t inverted, double wall) {
      const report::OrganError e = report::organError(*ref, u);
      std::printf("| %s | %zu | %s | %.3f | %+.1f %% | %.3f | %zu | %.1f |\n", c.name.c_str(), c.mesh.position.size(),
                  method.c_str(), 1e3 * e.maxU, e.maxUErrorPct, e.l2, inverted, wall);
      std::fflush(stdout);
    };
    std::printf("| %s | %zu | reference C3D10 (%zu points, change %.2f %%) | %.3f | | | | %.0f |\n", c.name.c_str(),
                c.mesh.position.size(), ref->points.back(), 100 * ref->change, 1e3 * ref->maxU.back(), ref->wallS);
    if (cs.empty()) continue;
    const CalculixResult lin = calculixStatic(c.mesh, c.settings, report::fixedFlags(c.mesh, c.settings),
                                              ctx.outdir / "calculix", report::slug(c.name) + "_c3d4", Element::C3D4);
    row("C3D4 native", lin.displacement, 0, lin.wallS);
    for (double n : points)
      for (double k : cs) {
        sim::Settings s = c.settings;
        s.material.stabilization = k;
        s.integration = integration;
        if (support > 0.0) s.support = support;
        const report::OrganRun r = report::settleOrgan(c, s, report::watchedVertex(c, *ref), std::size_t(n));
        const std::string at = methodSuffix(integration, support) + (n > 0 ? " on " + std::to_string(r.points) + " simulation points" : std::string());
        row("meshless c = " + report::num(k) + at + (r.converged ? "" : " (not settled)"), r.displacement, r.invertedTets,
            r.wallS);
      }
  }
  return 0;
}

const bool registered = add("organs", "the organ cases against refined CalculiX references (study table)", &benchOrgans);

}  // namespace
}  // namespace mfem::bench
