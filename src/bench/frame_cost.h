#pragma once
// The frame-cost measurements shared by `meshless-bench substeps`, `meshless-bench stabilization` and
// report experiment 8: each runs its cases, prints a Markdown table on stdout row by row as it
// goes (long runs show progress) and returns the rows and the same table. They need a current GL
// 4.5 context (a gl::HeadlessContext).
#include <cmath>
#include <filesystem>
#include <string>
#include <vector>

namespace mfem::bench {

// Automatic substeps against the smallest stable fixed count (bench_substeps.cpp has the method).
struct SubstepRow {
  std::string scene, backend;
  int motionMost = 0, dragMost = 0;
  double motionMean = 0.0, dragMean = 0.0;
  int limit = 0;  // smallest stable fixed count; 0 when the automatic count itself was not stable
  double msPerSubstep = 0.0, simMsPerFrame = 0.0, haptMs = 0.0;
  // CPU rows only (NaN / 0 on the GPU's): the largest state omega_max^2 over the rest one among the
  // sampled frames (core::estimateSpectrum every 5th frame of the script), and the count a plan at
  // that state's own omega_max^2 would run there (the rule's margin kept), at most.
  double stateRise = NAN;
  int stateMost = 0;
  double ratio() const;  // max(motionMost, dragMost) / limit; NaN without a limit
};
struct SubstepTable {
  std::vector<SubstepRow> rows;
  std::string markdown;
};
// scenes: names under data/scenes; frames: the motion phase (the drag runs frames / 2); size: the
// HAPT image side in pixels (0: no HAPT timing).
SubstepTable substepRows(const std::vector<std::string>& scenes,
                         const std::vector<std::string>& backends, int frames, int size);

// ms per substep with and without the tet stabilisation (bench_stabilization.cpp has the method).
struct StabilizationRow {
  std::string scene;
  std::size_t points = 0;
  double mlsPairsPerPoint = 0.0, tetPairsPerPoint = 0.0, c = 0.0;
  double cpuPlain = 0.0, cpuStabilized = 0.0, gpuPlain = 0.0, gpuStabilized = 0.0;  // ms per substep
};
struct StabilizationTable {
  std::vector<StabilizationRow> rows;
  std::string markdown;
};
StabilizationTable stabilizationRows(const std::vector<std::string>& scenes, int repeats);

// The liver as a user times it, `meshless-fem --headless --frames 120` (its default scene) with
// each backend, wall seconds, the fastest of `repeats` interleaved runs of a baseline build's
// program and this build's.
struct HeadlineRow {
  std::string backend;
  double baselineSeconds = 0.0, seconds = 0.0;
};
struct HeadlineTable {
  std::vector<HeadlineRow> rows;
  std::string markdown;
};
HeadlineTable headlineRows(const std::filesystem::path& baseline, const std::filesystem::path& current, int repeats);
// The meshless-fem program beside the running meshless-bench (the same build).
std::filesystem::path thisBuildsViewer();

}  // namespace mfem::bench
