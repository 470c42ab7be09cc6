#pragma once
// Checks of an energy and its forces, shared by the elasticity and stabilisation tests.
// expectForceIsMinusEnergyGradient: force = -dE/dx by central differences: for a few points and every
// axis, CpuSolver::internalForces() at x against the difference quotient of CpuSolver::elasticEnergy()
// (at rest velocities). Leaves the solver at the last perturbed state.
#include "sim/cpu/cpu_solver.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <vector>

namespace mfem::test {

inline void expectForceIsMinusEnergyGradient(sim::cpu::CpuSolver& solver, const std::vector<glm::dvec3>& x) {
  const std::vector<glm::dvec3> still(x.size(), glm::dvec3(0.0));
  solver.setState(x, still);
  const auto f = solver.internalForces();
  double largest = 0.0;
  for (const glm::dvec3& v : f) largest = std::max(largest, glm::length(v));
  ASSERT_GT(largest, 1e-6) << "the state must be deformed, else the check tests nothing";  // N
  constexpr double kStep = 1e-6;      // m, against coordinates of ~0.1 m
  constexpr double kRelative = 1e-5;  // the difference quotient's truncation and round-off
  for (std::size_t p : {0u, 7u, 13u, 20u, 35u})
    for (int c = 0; c < 3; ++c) {
      auto plus = x, minus = x;
      plus[p][c] += kStep;
      minus[p][c] -= kStep;
      solver.setState(plus, still);
      const double ep = solver.elasticEnergy();
      solver.setState(minus, still);
      const double em = solver.elasticEnergy();
      const double expected = -(ep - em) / (2 * kStep);
      EXPECT_NEAR(f[p][c], expected, kRelative * (std::abs(expected) + glm::length(f[p]))) << "point " << p << " axis " << c;
    }
}

// sum_i |f_i|, N.
inline double sumNorm(const std::vector<glm::dvec3>& f) {
  double s = 0.0;
  for (const glm::dvec3& v : f) s += glm::length(v);
  return s;
}

// The internal forces at x (set at rest velocities) sum to zero and have zero torque about the
// origin, to kCancellation of sum |f|; the state must load the body (sum |f| > 1 N).
inline void expectForcesSumToZeroWithZeroTorque(sim::cpu::CpuSolver& solver, const std::vector<glm::dvec3>& x) {
  solver.setState(x, std::vector<glm::dvec3>(x.size(), glm::dvec3(0.0)));
  const auto f = solver.internalForces();
  glm::dvec3 sum(0.0), torque(0.0);
  for (std::size_t i = 0; i < f.size(); ++i) {
    sum += f[i];
    torque += glm::cross(x[i], f[i]);
  }
  const double norm = sumNorm(f);
  ASSERT_GT(norm, 1.0);
  constexpr double kCancellation = 1e-12;
  EXPECT_LT(glm::length(sum), kCancellation * norm);
  EXPECT_LT(glm::length(torque), kCancellation * norm);
}

// The worst relative drift of the leap-frog energy 1/2 sum m v_{n-1/2} . v_{n+1/2} + U(x_n) from its
// start over `steps` substeps of dt (CpuSolver.UndampedBeamEnergyStaysBoundedAtTheAutomaticDt
// explains the product form), from the solver's current state.
inline double worstLeapfrogEnergyDrift(sim::cpu::CpuSolver& solver, double dt, int steps) {
  const double e0 = solver.elasticEnergy();
  double worst = 0.0;
  for (int k = 0; k < steps; ++k) {
    const double U = solver.elasticEnergy();
    const std::vector<glm::dvec3> before = solver.velocity();
    solver.substep(dt);
    double K = 0.0;
    for (std::size_t i = 0; i < before.size(); ++i) K += 0.5 * solver.pointData().mass[i] * glm::dot(before[i], solver.velocity()[i]);
    if (k > 0) worst = std::max(worst, std::abs(K + U - e0) / e0);
  }
  return worst;
}

}  // namespace mfem::test
