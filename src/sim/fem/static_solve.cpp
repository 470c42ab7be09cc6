// CorotatedFem::solveStatic: equilibrium by re-rotated linear solves (fixed-point on R_e).
#include "sim/fem/corotated_fem.h"

#include <chrono>

namespace mfem::fem {

namespace {
double msSince(std::chrono::steady_clock::time_point start) {
  return std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
}
}  // namespace

StaticResult CorotatedFem::solveStatic() {
  const auto start = std::chrono::steady_clock::now();
  v_.setZero();
  accelerationValid_ = false;
  const Eigen::VectorXd external = freePart(externalForces());
  // Without external load the residual is measured in newtons.
  const double reference = external.norm() > 0.0 ? external.norm() : 1.0;
  StaticResult result;
  for (;;) {
    assembleAtCurrentPositions();
    const Eigen::VectorXd residual = external + freePart(force_);
    result.relativeResidual = residual.norm() / reference;
    if (result.relativeResidual <= options_.staticTolerance) {
      result.converged = true;
      break;
    }
    if (result.iterations >= options_.staticMaxIterations) break;
    const Eigen::VectorXd dx = solve(0.0, 1.0, residual, options_.staticCgTolerance);
    result.cgIterations += counters_.lastCgIterations;
    addFreePart(dx, 1.0, x_);
    ++result.iterations;
  }
  counters_.lastStepMs = msSince(start);
  return result;
}

}  // namespace mfem::fem
