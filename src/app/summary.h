#pragma once
// The headless run's progress line, printed once per simulated second:
//   "t=2.00 s  frame 120  substeps 9  kinetic 1.234e-04 J  max|u| 5.678e-03 m  inverted tets 0"
#include "app/simulation.h"

#include <string>

namespace mfem::app {

std::string summaryLine(double time, int frame, int substeps, const Summary& s);
// True when [previous, current] (s) crosses a whole second: the frames that print a line.
bool crossesSecond(double previous, double current);

}  // namespace mfem::app
