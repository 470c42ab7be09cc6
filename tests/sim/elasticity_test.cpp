#include "sim/cpu/elasticity.h"

#include <gtest/gtest.h>

using namespace mfem::sim::cpu;

TEST(Elasticity, KernelsVanishAtSupport) {
  EXPECT_EQ(kernelPoly6(1.0), 0.0);
  EXPECT_EQ(kernelSpiky(1.0), 0.0);
  EXPECT_EQ(kernelBlobby(1.0), 0.0);
}
