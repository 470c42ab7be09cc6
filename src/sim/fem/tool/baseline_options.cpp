#include "sim/fem/tool/baseline_options.h"

#include "mesh/shared_data.h"

#include <cmath>
#include <cstdlib>
#include <stdexcept>

namespace mfem::fem::tool {

namespace {
double number(const std::string& flag, const std::string& text) {
  std::size_t used = 0;
  double value = 0.0;
  try {
    value = std::stod(text, &used);
  } catch (const std::exception&) {
    used = 0;
  }
  if (used != text.size() || !std::isfinite(value)) throw std::invalid_argument(flag + ": not a number: '" + text + "'");
  return value;
}

// "b40" means <shared data>/beam_benchmark/b40.node; anything else is a path.
std::filesystem::path resolveMesh(const std::string& name) {
  if (name.find('/') != std::string::npos || name.find('.') != std::string::npos) return name;
  return mesh::sharedDataDir() / "beam_benchmark" / (name + ".node");
}
}  // namespace

std::string usage() {
  return "usage: meshless-fem-baseline --mesh b20|b40|b80|FILE.node [options]\n"
         "  Cantilever from rest under gravity (-z), vertices of FILE.fix0 fixed, tip vertex from FILE.tip.\n"
         "  --integrator newmark|euler   (default newmark)\n"
         "  --dt S          time step (default 1e-3)\n"
         "  --T S           simulated time (default 1)\n"
         "  --E PA --nu NU --rho KG_M3   material (default 1e8, 0.3, 1000)\n"
         "  --alpha A --beta B           Rayleigh damping (default 0, 0)\n"
         "  --precond jacobi|ic          CG preconditioner (default jacobi)\n"
         "  --cg-tol TOL    CG relative residual per step (default 1e-8)\n"
         "  --no-static     skip the static solve\n"
         "  --every N       write every N-th step (default 1)\n"
         "  --out FILE      CSV file (default stdout); the summary goes to stderr\n"
         "CSV columns: step,t,tip_ux,tip_uy,tip_uz,step_ms (m, s, ms)\n";
}

BaselineOptions parseBaselineOptions(const std::vector<std::string>& args) {
  BaselineOptions o;
  for (std::size_t i = 0; i < args.size(); ++i) {
    const std::string& flag = args[i];
    if (flag == "--help" || flag == "-h") return BaselineOptions{};
    if (flag == "--no-static") {
      o.runStatic = false;
      continue;
    }
    if (i + 1 >= args.size()) throw std::invalid_argument(flag + ": missing value (or unknown flag)");
    const std::string& value = args[++i];
    if (flag == "--mesh") o.mesh = resolveMesh(value);
    else if (flag == "--integrator" && (value == "newmark" || value == "euler"))
      o.integrator = value == "newmark" ? Integrator::Newmark : Integrator::BackwardEuler;
    else if (flag == "--precond" && (value == "jacobi" || value == "ic"))
      o.solver.preconditioner = value == "jacobi" ? Preconditioner::Jacobi : Preconditioner::IncompleteCholesky;
    else if (flag == "--dt") o.dt = number(flag, value);
    else if (flag == "--T") o.duration = number(flag, value);
    else if (flag == "--E") o.material.youngModulus = number(flag, value);
    else if (flag == "--nu") o.material.poissonRatio = number(flag, value);
    else if (flag == "--rho") o.material.density = number(flag, value);
    else if (flag == "--alpha") o.material.rayleighMass = number(flag, value);
    else if (flag == "--beta") o.material.rayleighStiffness = number(flag, value);
    else if (flag == "--cg-tol") o.solver.cgTolerance = number(flag, value);
    else if (flag == "--every") o.every = static_cast<int>(number(flag, value));
    else if (flag == "--out") o.out = value;
    else throw std::invalid_argument("unknown flag or bad value: " + flag + " " + value);
  }
  if (o.mesh.empty()) throw std::invalid_argument("--mesh is required");
  if (!(o.dt > 0.0) || !(o.duration >= 0.0) || o.every < 1) throw std::invalid_argument("need dt > 0, T >= 0, every >= 1");
  return o;
}

}  // namespace mfem::fem::tool
