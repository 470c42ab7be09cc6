#include "app/summary.h"

#include <gtest/gtest.h>

using namespace mfem::app;

TEST(Summary, SixtyFramesOfASixtiethCrossOneSecondOnce) {
  const double dt = 1.0 / 60.0;
  int crossings = 0, at = -1;
  for (int frame = 1; frame <= 150; ++frame)
    if (crossesSecond((frame - 1) * dt, frame * dt)) {
      ++crossings;
      if (at < 0) at = frame;
    }
  EXPECT_EQ(crossings, 2);
  EXPECT_EQ(at, 60);
}

TEST(Summary, LineHoldsTimeSubstepsEnergyAndDisplacement) {
  const std::string line = summaryLine(2.0, 120, 9, {1.5e-4, 2.5e-3, 7});
  EXPECT_NE(line.find("t=2.00 s"), std::string::npos) << line;
  EXPECT_NE(line.find("substeps 9"), std::string::npos) << line;
  EXPECT_NE(line.find("1.500e-04 J"), std::string::npos) << line;
  EXPECT_NE(line.find("2.500e-03 m"), std::string::npos) << line;
  EXPECT_NE(line.find("inverted tets 7"), std::string::npos) << line;
}
