#pragma once
// runHeadless: `--headless`. Runs options.frames (default kDefaultHeadlessFrames) frames of the
// opened input without a display and prints a summary line to `log` at every simulated second.
// The GPU backend (and --screenshot with either backend) uses a gl::HeadlessContext of --size;
// --backend cpu without --screenshot touches no GL at all. At exit: --export files (one readback
// of the positions) and --screenshot (the last frame drawn once offscreen, one pixel readback).
// Throws std::runtime_error (or a subclass) with the reason on failure, RunFailure when the run
// itself failed (no export or screenshot is written then):
//   both backends: "watchdog restored the state K time(s), first noticed at frame N: <cause>" after
//     the last frame (the CPU watchdog checks every frame, the GPU one as its checks arrive). Each restore is also logged as it is noticed ("watchdog: ..."), and the
//     per-second summary describes the state after the watchdog's check (and restore);
//   CPU backend: "non-finite state at frame N (t=T s): ..." should a state stay non-finite after
//     its watchdog (checked after every frame; the run stops there).
#include "app/open_input.h"
#include "app/options.h"

#include <ostream>
#include <stdexcept>

namespace mfem::app {

class RunFailure : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

void runHeadless(const Options& options, Input input, std::ostream& log);

}  // namespace mfem::app
