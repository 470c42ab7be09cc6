#pragma once
// Command line of meshless-fem-baseline (see usage()).
#include "sim/fem/corotated_fem.h"

#include <filesystem>
#include <string>
#include <vector>

namespace mfem::fem::tool {

struct BaselineOptions {
  std::filesystem::path mesh;   // the TetGen .node file; .ele, .fix0 and .tip lie beside it
  Integrator integrator = Integrator::Newmark;
  double dt = 1e-3;             // s
  double duration = 1.0;        // T, s of simulated time
  Material material;            // E = 1e8 Pa, nu = 0.3, rho = 1000 by default (REFERENCE.md)
  SolverOptions solver;
  double gravity = 9.81;        // m/s^2 along -z
  bool runStatic = true;
  std::filesystem::path out;    // CSV file; empty = stdout
  int every = 1;                // write every n-th step (timing still covers all)
};

std::string usage();
// Throws std::invalid_argument naming the bad argument. `--help` gives an options.mesh that is empty.
BaselineOptions parseBaselineOptions(const std::vector<std::string>& args);

}  // namespace mfem::fem::tool
