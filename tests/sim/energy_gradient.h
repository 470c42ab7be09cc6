#pragma once
// Force = -dE/dx by central differences: for a few points and every axis, CpuSolver::internalForces()
// at x against the difference quotient of CpuSolver::elasticEnergy() (at rest velocities). Leaves the
// solver at the last perturbed state.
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

}  // namespace mfem::test
