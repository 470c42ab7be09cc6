#pragma once
// runHeadless: `--headless`. Runs options.frames (default kDefaultHeadlessFrames) frames of the
// opened input without a display and prints a summary line to `log` at every simulated second.
// The GPU backend (and --screenshot with either backend) uses a gl::HeadlessContext of --size;
// --backend cpu without --screenshot touches no GL at all. At exit: --export files (one readback
// of the positions) and --screenshot (the last frame drawn once offscreen, one pixel readback).
// Throws std::runtime_error (or a subclass) with the reason on failure.
#include "app/open_input.h"
#include "app/options.h"

#include <ostream>

namespace mfem::app {

void runHeadless(const Options& options, Input input, std::ostream& log);

}  // namespace mfem::app
