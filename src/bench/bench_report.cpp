// meshless-bench report OUTDIR [--quick] [--only LIST]: the evidence report. Runs the
// experiments (report_*.cpp), writes their CSV files and PNG plots into OUTDIR and REPORT.md
// beside them. --quick is the CI size (a few minutes on 2 cores); --only 1,3 runs a subset.
#include "bench/registry.h"
#include "bench/report_experiments.h"
#include "bench/report_gpu.h"
#include "gl/headless_context.h"

#include <cstdio>
#include <ctime>
#include <exception>
#include <fstream>
#include <set>
#include <sstream>
#include <thread>

namespace mfem::bench::report {
namespace {

std::string cpuModel() {
  std::ifstream in("/proc/cpuinfo");
  for (std::string line; std::getline(in, line);)
    if (line.rfind("model name", 0) == 0 && line.find(':') != std::string::npos)
      return line.substr(line.find(':') + 2);
  return "unknown CPU";
}

// The GL side comes from a context made here, so the line says what the GPU rows really ran on.
std::string describeMachine() {
  std::ostringstream s;
  s << cpuModel() << ", " << std::thread::hardware_concurrency()
    << " hardware threads (shared with other developers while this ran), ";
  try {
    gl::HeadlessContext context;
    s << (gpuIsSoftware() ? "Mesa llvmpipe (software GL), no GPU" : "GPU: " + gpuDeviceName());
  } catch (const std::exception& error) {
    s << "no GL 4.5 context (" << error.what() << ")";
  }
  return s.str();
}

struct Experiment {
  int number;
  std::string (*run)(const Context&);
};

std::string header(const Context& ctx) {
  std::ostringstream md;
  const std::time_t now = std::time(nullptr);
  char date[64];
  std::strftime(date, sizeof date, "%Y-%m-%d %H:%M UTC", std::gmtime(&now));
  md << "# meshless-fem: evidence report" << (ctx.quick ? " (--quick)" : "") << "\n\n"
     << "Generated " << date << " by `" << ctx.command << "`.\n\n"
     << "Machine: " << ctx.machine << ". Every timing below is wall-clock on this machine while other "
        "developers were compiling and testing on the same 2 cores, so timings carry noise of tens of percent; "
        "accuracy numbers do not depend on it. 'Meshless CPU' runs are the double-precision CPU reference solver "
        "(`sim::cpu::CpuSolver`, all threads); 'meshless GPU' runs (experiments 1, 2 and 5) are the float32 "
        "transform-feedback solver (`sim::gpu::GpuSolver`) on the GL named above; FEM runs are the corotated linear-tet baseline (`fem::CorotatedFem`, one Newton "
        "step per time step, Jacobi-preconditioned CG, single-threaded). Figures and CSV files are in this folder.\n\n";
  return md.str();
}

int usage() {
  std::fprintf(stderr, "usage: meshless-bench report OUTDIR [--quick] [--only 1,2,...]\n");
  return 2;
}

}  // namespace

int benchReport(const std::vector<std::string>& args) {
  Context ctx;
  std::set<int> only;
  for (std::size_t i = 0; i < args.size(); ++i) {
    if (args[i] == "--quick") ctx.quick = true;
    else if (args[i] == "--only" && i + 1 < args.size()) {
      std::istringstream list(args[++i]);
      for (std::string item; std::getline(list, item, ',');) only.insert(std::atoi(item.c_str()));
    } else if (!args[i].empty() && args[i][0] != '-' && ctx.outdir.empty()) ctx.outdir = args[i];
    else return usage();
  }
  if (ctx.outdir.empty()) return usage();
  std::filesystem::create_directories(ctx.outdir);
  ctx.command = "meshless-bench report " + ctx.outdir.string() + (ctx.quick ? " --quick" : "");
  ctx.machine = describeMachine();
  const Experiment experiments[] = {{1, &staticAccuracy}, {2, &errorVsCost}, {3, &stabilityMap},
                                    {4, &extremeCases}, {5, &framesAndScaling}, {6, &organStatics}};
  std::string body;
  int failures = 0;
  for (const auto& e : experiments) {
    if (!only.empty() && !only.count(e.number)) continue;
    progress(ctx, "experiment " + std::to_string(e.number) + " starts");
    try {
      body += e.run(ctx);
    } catch (const std::exception& error) {
      ++failures;
      body += "## " + std::to_string(e.number) + ". FAILED\n\nThe experiment stopped: `" + std::string(error.what()) +
              "`\n\n";
      progress(ctx, "experiment " + std::to_string(e.number) + " FAILED: " + error.what());
    }
  }
  std::ofstream md(ctx.outdir / "REPORT.md");
  md << header(ctx) << body << "---\nTotal report time: " << fixed(secondsSince(ctx.start), 0) << " s.\n";
  if (!md) return std::fprintf(stderr, "report: cannot write %s\n", (ctx.outdir / "REPORT.md").c_str()), 1;
  progress(ctx, "wrote " + (ctx.outdir / "REPORT.md").string());
  return failures ? 1 : 0;
}

namespace {
const bool registered = add("report", "OUTDIR [--quick]: the evidence report (CSV, PNG, REPORT.md)", &benchReport);
}  // namespace

}  // namespace mfem::bench::report
