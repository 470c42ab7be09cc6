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

void CorotatedFem::stepBackwardEuler(double dt) {
  const double alpha = material_.rayleighMass, beta = material_.rayleighStiffness;
  const Eigen::VectorXd force = freePart(force_ + externalForces());
  const Eigen::VectorXd v = freePart(v_);
  const Eigen::VectorXd kv = stiffness_ * v;
  // M dv = dt (f(x_n) - dt K' v_{n+1} - C v_{n+1}), solved for dv = v_{n+1} - v_n.
  const Eigen::VectorXd rhs = dt * (force - alpha * freeMass_.cwiseProduct(v) - (beta + dt) * kv);
  const Eigen::VectorXd dv = solve(1.0 + dt * alpha, dt * beta + dt * dt, rhs, options_.cgTolerance);
  addFreePart(dv, 1.0, v_);
  x_ += dt * v_;
  accelerationValid_ = false;
}

void CorotatedFem::stepNewmark(double dt) {
  const double alpha = material_.rayleighMass, beta = material_.rayleighStiffness;
  const Eigen::VectorXd force = freePart(force_ + externalForces());
  const Eigen::VectorXd v = freePart(v_);
  if (!accelerationValid_) {
    const Eigen::VectorXd damping = alpha * freeMass_.cwiseProduct(v) + beta * (stiffness_ * v);
    acceleration_.setZero();
    addFreePart((force - damping).cwiseQuotient(freeMass_), 1.0, acceleration_);
  }
  const Eigen::VectorXd a = freePart(acceleration_);
  const Eigen::VectorXd dxPredicted = dt * v + dt * dt * (0.5 - kNewmarkBeta) * a;
  const Eigen::VectorXd vPredicted = v + (1.0 - kNewmarkGamma) * dt * a;
  const double massScale = 1.0 + kNewmarkGamma * dt * alpha;
  const double stiffnessScale = kNewmarkGamma * dt * beta + kNewmarkBeta * dt * dt;
  // (M + gamma dt C + beta dt^2 K') a_{n+1} = f(x_n) - K' dx_pred - C v_pred, solved for da = a_{n+1} - a_n.
  const Eigen::VectorXd rhs = force - stiffness_ * (dxPredicted + beta * vPredicted + stiffnessScale * a) -
                              freeMass_.cwiseProduct(alpha * vPredicted + massScale * a);
  const Eigen::VectorXd aNext = a + solve(massScale, stiffnessScale, rhs, options_.cgTolerance);
  addFreePart(dxPredicted + kNewmarkBeta * dt * dt * aNext, 1.0, x_);
  acceleration_.setZero();
  addFreePart(aNext, 1.0, acceleration_);
  v_.setZero();
  addFreePart(vPredicted + kNewmarkGamma * dt * aNext, 1.0, v_);
  accelerationValid_ = true;
}

}  // namespace mfem::fem
