// meshless-fem-baseline: the corotated FEM cantilever benchmark of shared/data/beam_benchmark/REFERENCE.md.
// Static sag, then a dynamic run from rest under gravity; CSV of the tip displacement per step.
#include "mesh/load_mesh.h"
#include "sim/fem/beam_files.h"
#include "sim/fem/corotated_fem.h"
#include "sim/fem/tool/baseline_options.h"

#include <cmath>
#include <ctime>
#include <cstdio>
#include <fstream>
#include <iostream>
#include <memory>

namespace {
using namespace mfem;

struct Problem {
  mesh::TetMesh mesh;
  std::vector<std::uint32_t> fixed;
  std::uint32_t tip = 0;
};

Problem loadProblem(const std::filesystem::path& node) {
  Problem p;
  p.mesh = mesh::loadMesh(node);
  std::filesystem::path side = node;
  p.fixed = fem::readVertexList(side.replace_extension(".fix0"), p.mesh.position.size());
  p.tip = fem::readTipVertex(side.replace_extension(".tip"), p.mesh.position.size());
  return p;
}

void runStatic(const Problem& p, const fem::tool::BaselineOptions& o, const glm::dvec3& g) {
  fem::CorotatedFem fem(p.mesh, o.material, p.fixed, g, o.solver);
  const fem::StaticResult r = fem.solveStatic();
  const glm::dvec3 u = fem.displacement(p.tip);
  std::fprintf(stderr, "static: tip u = (%.6e, %.6e, %.6e) m, sag %.4f mm, %d iterations, %d CG iterations, %.1f ms%s\n",
               u.x, u.y, u.z, -1e3 * u.z, r.iterations, r.cgIterations, fem.counters().lastStepMs,
               r.converged ? "" : " (NOT converged)");
}

void runDynamic(const Problem& p, const fem::tool::BaselineOptions& o, const glm::dvec3& g, std::ostream& csv) {
  fem::CorotatedFem fem(p.mesh, o.material, p.fixed, g, o.solver);
  const long steps = std::lround(o.duration / o.dt);
  csv << "step,t,tip_ux,tip_uy,tip_uz,step_ms\n";
  double totalMs = 0.0;
  const std::clock_t cpuStart = std::clock();
  for (long s = 1; s <= steps; ++s) {
    fem.step(o.dt, o.integrator);
    totalMs += fem.counters().lastStepMs;
    if (s % o.every != 0 && s != steps) continue;
    const glm::dvec3 u = fem.displacement(p.tip);
    char line[160];
    std::snprintf(line, sizeof line, "%ld,%.9g,%.9e,%.9e,%.9e,%.4f\n", s, s * o.dt, u.x, u.y, u.z,
                  fem.counters().lastStepMs);
    csv << line;
  }
  const double cpuMs = 1e3 * double(std::clock() - cpuStart) / CLOCKS_PER_SEC;  // includes CSV output
  const fem::Counters& c = fem.counters();
  std::fprintf(stderr,
               "dynamic: %s dt %g, %ld steps, %.3f ms/step (assembly %.3f, solve %.3f), %.1f CG iterations/step, "
               "%.2f wall s per simulated s; process CPU %.3f ms/step\n",
               o.integrator == fem::Integrator::Newmark ? "newmark" : "euler", o.dt, steps,
               steps ? totalMs / steps : 0.0, steps ? c.assemblyMs / steps : 0.0, steps ? c.solveMs / steps : 0.0,
               steps ? double(c.cgIterations) / steps : 0.0, o.duration > 0 ? totalMs / 1e3 / o.duration : 0.0, steps ? cpuMs / steps : 0.0);
}
}  // namespace

int main(int argc, char** argv) {
  try {
    const fem::tool::BaselineOptions o = fem::tool::parseBaselineOptions({argv + 1, argv + argc});
    if (o.mesh.empty()) {
      std::cout << fem::tool::usage();
      return 0;
    }
    const Problem p = loadProblem(o.mesh);
    std::fprintf(stderr, "mesh %s: %zu vertices, %zu tets, %zu fixed, tip %u; single-threaded\n", o.mesh.c_str(),
                 p.mesh.position.size(), p.mesh.tets.size(), p.fixed.size(), p.tip);
    const glm::dvec3 g(0.0, 0.0, -o.gravity);
    if (o.runStatic) runStatic(p, o, g);
    std::unique_ptr<std::ofstream> file;
    if (!o.out.empty()) {
      file = std::make_unique<std::ofstream>(o.out);
      if (!*file) throw std::runtime_error(o.out.string() + ":0: cannot open for writing");
    }
    runDynamic(p, o, g, file ? *file : std::cout);
    return 0;
  } catch (const std::exception& e) {
    std::cerr << "meshless-fem-baseline: " << e.what() << "\n" << (dynamic_cast<const std::invalid_argument*>(&e) ? fem::tool::usage() : "");
    return 1;
  }
}
