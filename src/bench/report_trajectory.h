#pragma once
// Experiment 2 (error against run time), shared by report_trajectory.cpp (the runs, the CSV file
// and the section) and report_trajectory_output.cpp (plots, table, computed findings).
#include "bench/report_common.h"
#include "bench/report_runs.h"
#include "bench/report_table.h"
#include "sim/core/settings.h"

#include <limits>
#include <map>
#include <string>
#include <vector>

namespace mfem::bench::report::trajectory {

inline constexpr double kDuration = 1.0;      // s simulated, as REFERENCE.md's table
inline constexpr double kSampleEvery = 1e-3;  // s between trajectory samples (every step when dt is larger)
inline constexpr double kReferenceDt = 1e-4;  // REFERENCE.md: Newmark dt = 1e-4 is the reference
// Continuum reference: CalculiX's finest-grid sag and first frequency (80x8x8 bricks).
inline constexpr double kContinuumSagM = 14.729e-3, kContinuumF1Hz = 5.0923;
// The automatic substep rule's default fraction of the stability limit (sim::Settings::spectralSafety).
inline const double kDefaultSafety = sim::Settings{}.spectralSafety;

struct Case {
  std::string method, mesh, label;  // method: "meshless CPU", "meshless GPU", "FEM ..."; label: the file stem
  double dt = 0, safety = 0;        // safety: meshless dt as a fraction of the stability limit 2 / omega_max, 0 for FEM
  Run run;
  double errContinuum = 0, errSameMesh = 0, f1Hz = 0;
  // meshless GPU only: maxRelativeTipDifference against the CPU run of the same mesh and C.
  double gpuVsCpu = std::numeric_limits<double>::quiet_NaN();
};

std::string dtName(double dt);  // "1/60", "1/240" or %.3g

// error_vs_cost.png (Pareto front per method) and tip_trajectories.png. gpuDevice labels the GPU curve.
void plots(const Context& ctx, const std::vector<Case>& cases, const std::map<std::string, Run>& references,
           const std::string& gpuDevice);
// error_vs_cost.csv and the section's table, one row per case.
Table table(const std::vector<Case>& cases);
// The computed finding paragraph and the GPU-against-CPU check (gpuSoftware: the GL is llvmpipe).
std::string findings(const std::vector<Case>& cases, const std::string& gpuDevice, bool gpuSoftware);

}  // namespace mfem::bench::report::trajectory
