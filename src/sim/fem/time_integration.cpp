// CorotatedFem's implicit time steps: backward Euler and Newmark (average acceleration).
// Every step linearises about the rotations R_e at the start of the step (stiffness warping), so each
// step costs one assembly and one CG solve on the free DOFs.
#include "sim/fem/corotated_fem.h"

#include <chrono>
#include <stdexcept>

namespace mfem::fem {

namespace {
double msSince(std::chrono::steady_clock::time_point start) {
  return std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
}
constexpr double kNewmarkBeta = 0.25;   // average acceleration: unconditionally stable, no numerical damping
constexpr double kNewmarkGamma = 0.5;
}  // namespace

void CorotatedFem::step(double dt, Integrator integrator) {
  if (!(dt > 0.0)) throw std::invalid_argument("step: dt must be > 0");
  const auto start = std::chrono::steady_clock::now();
  for (std::size_t i = 0; i < freeDof_.size(); ++i) {
    if (freeDof_[i] < 0) v_.segment<3>(3 * i).setZero();
  }
  assembleAtCurrentPositions();
  if (integrator == Integrator::BackwardEuler) {
    stepBackwardEuler(dt);
  } else {
    stepNewmark(dt);
  }
  ++counters_.steps;
  counters_.lastStepMs = msSince(start);
}

void CorotatedFem::setFreeState(const Eigen::VectorXd& xStart, const Eigen::VectorXd& dx, const Eigen::VectorXd& v) {
  x_ = xStart;
  addFreePart(dx, 1.0, x_);
  v_.setZero();
  addFreePart(v, 1.0, v_);
}

void CorotatedFem::stepBackwardEuler(double dt) {
  const double alpha = material_.rayleighMass, beta = material_.rayleighStiffness;
  const double massScale = 1.0 + dt * alpha, stiffnessScale = dt * beta + dt * dt;
  const Eigen::VectorXd external = freePart(externalForces());
  const Eigen::VectorXd xStart = x_, v = freePart(v_);
  // M dv = dt (f(x_n) - dt K' v_{n+1} - C v_{n+1}), solved for dv = v_{n+1} - v_n.
  const Eigen::VectorXd rhs =
      dt * (freePart(force_) + external - alpha * freeMass_.cwiseProduct(v) - (beta + dt) * (stiffness_ * v));
  Eigen::VectorXd vNext = v + solve(massScale, stiffnessScale, rhs, options_.cgTolerance);
  counters_.lastStepIterations = 1;
  for (int k = 1; k < options_.stepIterations; ++k) {
    setFreeState(xStart, dt * vNext, vNext);
    assembleAtCurrentPositions();
    // Residual of M (v - v_n) = dt (f(x_n + dt v) - C v) with the rotations of the current iterate.
    const Eigen::VectorXd residual =
        dt * (freePart(force_) + external - alpha * freeMass_.cwiseProduct(vNext) - beta * (stiffness_ * vNext)) -
        freeMass_.cwiseProduct(vNext - v);
    const Eigen::VectorXd dv = solve(massScale, stiffnessScale, residual, options_.cgTolerance);
    vNext += dv;
    counters_.lastStepIterations = k + 1;
    if (dv.norm() <= options_.stepTolerance * vNext.norm()) break;
  }
  setFreeState(xStart, dt * vNext, vNext);
  accelerationValid_ = false;
}

void CorotatedFem::stepNewmark(double dt) {
  const double alpha = material_.rayleighMass, beta = material_.rayleighStiffness;
  const double massScale = 1.0 + kNewmarkGamma * dt * alpha;
  const double stiffnessScale = kNewmarkGamma * dt * beta + kNewmarkBeta * dt * dt;
  const Eigen::VectorXd external = freePart(externalForces());
  const Eigen::VectorXd xStart = x_, v = freePart(v_);
  if (!accelerationValid_) {
    const Eigen::VectorXd damping = alpha * freeMass_.cwiseProduct(v) + beta * (stiffness_ * v);
    acceleration_.setZero();
    addFreePart((freePart(force_) + external - damping).cwiseQuotient(freeMass_), 1.0, acceleration_);
  }
  const Eigen::VectorXd a = freePart(acceleration_);
  const Eigen::VectorXd dxPredicted = dt * v + dt * dt * (0.5 - kNewmarkBeta) * a;
  const Eigen::VectorXd vPredicted = v + (1.0 - kNewmarkGamma) * dt * a;
  // (M + gamma dt C + beta dt^2 K') a_{n+1} = f(x_n) - K' dx_pred - C v_pred, solved for da = a_{n+1} - a_n.
  const Eigen::VectorXd rhs = freePart(force_) + external -
                              stiffness_ * (dxPredicted + beta * vPredicted + stiffnessScale * a) -
                              freeMass_.cwiseProduct(alpha * vPredicted + massScale * a);
  Eigen::VectorXd aNext = a + solve(massScale, stiffnessScale, rhs, options_.cgTolerance);
  counters_.lastStepIterations = 1;
  for (int k = 1; k < options_.stepIterations; ++k) {
    const Eigen::VectorXd vNext = vPredicted + kNewmarkGamma * dt * aNext;
    setFreeState(xStart, dxPredicted + kNewmarkBeta * dt * dt * aNext, vNext);
    assembleAtCurrentPositions();
    // Residual of M a + C v = f(x) at the end of the step, with the rotations of the current iterate.
    const Eigen::VectorXd residual = freePart(force_) + external - alpha * freeMass_.cwiseProduct(vNext) -
                                     beta * (stiffness_ * vNext) - freeMass_.cwiseProduct(aNext);
    const Eigen::VectorXd da = solve(massScale, stiffnessScale, residual, options_.cgTolerance);
    aNext += da;
    counters_.lastStepIterations = k + 1;
    if (da.norm() <= options_.stepTolerance * aNext.norm()) break;
  }
  setFreeState(xStart, dxPredicted + kNewmarkBeta * dt * dt * aNext, vPredicted + kNewmarkGamma * dt * aNext);
  acceleration_.setZero();
  addFreePart(aNext, 1.0, acceleration_);
  accelerationValid_ = true;
}

}  // namespace mfem::fem
