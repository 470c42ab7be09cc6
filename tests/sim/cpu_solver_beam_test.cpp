// The paper's cantilever (4 x 4 x 11 points, 0.3 x 0.3 x 1.0 m along +z, clamped at z = 0) against
// beam theory (docs/DESIGN.md section 7), kernel sensitivity and automatic substepping of a stiff material.
#include "sim/cpu/cpu_solver.h"

#include "lattice.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

using namespace mfem::sim;
using namespace mfem::sim::cpu;

namespace {

constexpr double kRho = 1000.0, kG = 9.81, kL = 1.0, kT = 0.3;

Settings clampedBeam(double E, double nu, Kernel kernel) {
  Settings s;
  s.material = {E, nu, kRho, 20.0, 0.0};  // c = 20 1/s: near-critical for the 3.4 Hz first mode at E = 5 MPa
  s.kernel = kernel;
  s.fixed = {{Vec3(-1), Vec3(1, 1, 1e-6)}};
  return s;
}

// Mean y displacement of the 16 points of the free end (z = L), m.
double tipDeflection(const CpuSolver& s) {
  double sum = 0.0;
  int count = 0;
  for (std::size_t i = 0; i < s.position().size(); ++i)
    if (s.pointData().restPosition[i].z > kL - 1e-9) {
      sum += s.position()[i].y - s.pointData().restPosition[i].y;
      ++count;
    }
  return sum / count;
}

}  // namespace

TEST(CpuSolverBeam, SagUnderGravityNearEulerBernoulliAndKernelDependent) {
  const double E = 5e6, nu = 0.3;
  const double eulerBernoulli = 3 * kRho * kG * std::pow(kL, 4) / (2 * E * kT * kT);  // 3.27 cm
  double sag[3];
  for (Kernel k : {Kernel::Normal, Kernel::Spiky, Kernel::Blobby}) {
    CpuSolver solver(mfem::test::beamMesh(), clampedBeam(E, nu, k), 0);
    for (int frame = 0; frame < 60; ++frame) solver.step();  // 1 s: ~10 damping times of the first mode
    sag[int(k)] = -tipDeflection(solver);
    double vmax = 0.0;
    for (const Vec3& v : solver.velocity()) vmax = std::max(vmax, glm::length(v));
    constexpr double kSettled = 1e-3;  // m/s; the tip moved ~4 cm, so it is at rest to ~0.1%
    EXPECT_LT(vmax, kSettled);
    RecordProperty("sagOverEulerBernoulli" + std::to_string(int(k)), std::to_string(sag[int(k)] / eulerBernoulli));
  }
  // Measured (support 2.0): normal 1.20, spiky 1.14, blobby 1.28 x Euler-Bernoulli, i.e. 1.10,
  // 1.04, 1.17 x Timoshenko (shear adds 9% at L/t = 3.3). The bound allows the coarse 4-point
  // thickness and the one-layer clamp, and still catches a factor-2 error (a lost 1/2 or 2 mu).
  constexpr double kLow = 0.8, kHigh = 1.5;
  for (double s : sag) {
    EXPECT_GT(s, kLow * eulerBernoulli);
    EXPECT_LT(s, kHigh * eulerBernoulli);
  }
  constexpr double kDistinct = 0.02;  // kernels must give visibly different beams (measured >= 5%)
  EXPECT_GT(std::abs(sag[0] - sag[1]), kDistinct * sag[0]);
  EXPECT_GT(std::abs(sag[0] - sag[2]), kDistinct * sag[0]);
  EXPECT_GT(std::abs(sag[1] - sag[2]), kDistinct * sag[0]);
}

TEST(CpuSolverBeam, AutoSubstepsKeepStiffNearlyIncompressibleBeamFinite) {
  Settings s = clampedBeam(1e9, 0.49, Kernel::Normal);
  s.material.damping = 0.0;
  CpuSolver solver(mfem::test::beamMesh(), s, 0);
  const int n = solver.substepsPerFrame();
  EXPECT_EQ(n, int(std::ceil(s.dt / solver.stableDt())));
  EXPECT_GT(n, 500);  // c_p = 4.1 km/s on a 0.1 m spacing: 850 substeps per 1/60 s frame (2300 by 0.3 a / c_p)
  // Static Euler-Bernoulli sag is 0.16 mm; undamped, the tip swings between 0 and about twice that.
  constexpr double kStaticSag = 1.6e-4, kBound = 1e-3;  // m: anything near kBound would be a blow-up
  double lowest = 0.0, highest = -kBound;
  for (int frame = 0; frame < 6; ++frame) {  // 0.1 s
    solver.step();
    lowest = std::min(lowest, tipDeflection(solver));
    highest = std::max(highest, tipDeflection(solver));
  }
  for (const Vec3& x : solver.position()) ASSERT_TRUE(std::isfinite(x.x + x.y + x.z));
  EXPECT_GT(lowest, -kBound);
  EXPECT_LT(lowest, -0.5 * kStaticSag);   // it sags downwards...
  EXPECT_LT(highest, 0.1 * kStaticSag);   // ...and swings back no higher than its start (higher modes aside)
}

TEST(CpuSolverBeam, FixedSubstepCountIsHonoured) {
  Settings s = clampedBeam(1e6, 0.3, Kernel::Normal);
  s.substeps = 7;
  CpuSolver solver(mfem::test::beamMesh(), s);
  EXPECT_EQ(solver.substepsPerFrame(), 7);
  s.substeps = 0;
  solver.setSettings(s);
  EXPECT_EQ(solver.substepsPerFrame(), int(std::ceil(s.dt / solver.stableDt())));
}
