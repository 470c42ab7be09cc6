// meshless-bench report OUTDIR [--quick] [--only LIST] [--baseline PROGRAM]: the evidence report.
// Runs the experiments (report_*.cpp), writes their CSV files and PNG plots into OUTDIR and
// REPORT.md beside them. --quick is the CI size (a few minutes on 2 cores). --only 1,3 runs a
// subset and replaces those sections of an existing OUTDIR/REPORT.md, keeping the others as they
// are: every section carries its own stamp (command, commit, machine, date, run time), so a
// report assembled from several runs still says what made each figure. --baseline PROGRAM: another
// build's meshless-fem, timed against this build's in experiment 8.
#include "bench/registry.h"
#include "bench/report_experiments.h"
#include "bench/report_gpu.h"
#include "gl/headless_context.h"

#include <array>
#include <cctype>
#include <cstdio>
#include <ctime>
#include <map>
#include <memory>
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
  s << cpuModel() << ", " << std::thread::hardware_concurrency() << " hardware threads, ";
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

// What `command` prints on stdout, trimmed ("" when it fails).
std::string commandOutput(const std::string& command) {
  std::unique_ptr<FILE, int (*)(FILE*)> pipe(popen(command.c_str(), "r"), pclose);
  if (!pipe) return {};
  std::string out;
  std::array<char, 256> buffer;
  while (std::fgets(buffer.data(), int(buffer.size()), pipe.get())) out += buffer.data();
  while (!out.empty() && (out.back() == '\n' || out.back() == ' ')) out.pop_back();
  return out;
}

// The source tree's commit, "with local changes" when tracked files differ from it.
std::string sourceCommit() {
  const std::string git = "git -C '" + std::filesystem::path(MFEM_DATA_DIR).parent_path().string() + "' ";
  const std::string hash = commandOutput(git + "rev-parse --short=10 HEAD 2>/dev/null");
  if (hash.empty()) return "an unknown commit (no git checkout)";
  const bool dirty = !commandOutput(git + "status --porcelain --untracked-files=no 2>/dev/null").empty();
  return "commit " + hash + (dirty ? " with local changes" : "");
}

std::string utcNow() {
  const std::time_t now = std::time(nullptr);
  char date[64];
  std::strftime(date, sizeof date, "%Y-%m-%d %H:%M UTC", std::gmtime(&now));
  return date;
}

std::string header(const Context& ctx) {
  std::ostringstream md;
  md << "# meshless-fem: evidence report" << (ctx.quick ? " (--quick)" : "") << "\n\n"
     << "Made by `meshless-bench report` (`src/bench/bench_report.cpp`). Each section starts with the command, the "
        "commit and the machine that made it. Timings are wall-clock on the machine named there and carry its noise "
        "(tens of percent on a shared 2-core machine); accuracy numbers do not depend on it. 'Meshless CPU' runs are "
        "the double-precision CPU reference solver (`sim::cpu::CpuSolver`, all threads); 'meshless GPU' runs are the "
        "float32 transform-feedback solver (`sim::gpu::GpuSolver`) on the GL the stamp names; FEM runs are the "
        "corotated linear-tet baseline (`fem::CorotatedFem`, one Newton step per time step, Jacobi-preconditioned CG, "
        "single-threaded). Figures and CSV files are in this folder.\n\n";
  return md.str();
}

// The sections of an earlier REPORT.md by number: each from its "## N." line up to the next one
// (or the end).
std::map<int, std::string> readSections(const std::filesystem::path& file) {
  std::map<int, std::string> sections;
  std::ifstream in(file);
  int current = 0;
  for (std::string line; std::getline(in, line);) {
    if (line.rfind("## ", 0) == 0 && line.size() > 3 && std::isdigit(static_cast<unsigned char>(line[3])))
      current = std::atoi(line.c_str() + 3);
    if (current > 0) sections[current] += line + "\n";
  }
  return sections;
}

int usage() {
  std::fprintf(stderr, "usage: meshless-bench report OUTDIR [--quick] [--only 1,2,...] [--baseline PROGRAM]\n");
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
    } else if (args[i] == "--baseline" && i + 1 < args.size()) {
      ctx.baseline = args[++i];
    } else if (!args[i].empty() && args[i][0] != '-' && ctx.outdir.empty()) ctx.outdir = args[i];
    else return usage();
  }
  if (ctx.outdir.empty()) return usage();
  std::filesystem::create_directories(ctx.outdir);
  ctx.machine = describeMachine();
  const std::string commit = sourceCommit();
  const Experiment experiments[] = {{1, &staticAccuracy}, {2, &errorVsCost},  {3, &stabilityMap},
                                    {4, &extremeCases},   {5, &framesAndScaling}, {6, &organStatics},
                                    {7, &simulationResolution}, {8, &frameCost}};
  const std::filesystem::path file = ctx.outdir / "REPORT.md";
  std::map<int, std::string> sections = only.empty() ? std::map<int, std::string>{} : readSections(file);
  int failures = 0;
  for (const auto& e : experiments) {
    if (!only.empty() && !only.count(e.number)) continue;
    progress(ctx, "experiment " + std::to_string(e.number) + " starts");
    const auto start = std::chrono::steady_clock::now();
    ctx.command = "meshless-bench report " + ctx.outdir.string() + (ctx.quick ? " --quick" : "") +
                  (only.empty() ? std::string() : " --only " + std::to_string(e.number)) +
                  (ctx.baseline.empty() || e.number != 8 ? std::string() : " --baseline " + ctx.baseline.string());
    ctx.stamp = "*Made by `" + ctx.command + "` at " + commit + " on " + ctx.machine + ", " + utcNow() + ".*";
    try {
      std::string text = e.run(ctx);
      if (text.find(ctx.stamp) == std::string::npos) {  // the stamp under the section's heading
        const std::size_t eol = text.find('\n');
        text.insert(eol == std::string::npos ? text.size() : eol + 1, "\n" + ctx.stamp + "\n");
      }
      sections[e.number] = text;
    } catch (const std::exception& error) {
      ++failures;
      sections[e.number] = "## " + std::to_string(e.number) + ". FAILED\n\n" + ctx.stamp +
                           "\n\nThe experiment stopped: `" + std::string(error.what()) + "`\n\n";
      progress(ctx, "experiment " + std::to_string(e.number) + " FAILED: " + error.what());
    }
    progress(ctx, "experiment " + std::to_string(e.number) + " took " + fixed(secondsSince(start), 0) + " s");
  }
  std::string body;
  for (const auto& [number, text] : sections) body += text;
  std::ofstream md(file);
  md << header(ctx) << body;
  if (!md) return std::fprintf(stderr, "report: cannot write %s\n", file.c_str()), 1;
  progress(ctx, "wrote " + file.string());
  return failures ? 1 : 0;
}

namespace {
const bool registered =
    add("report", "OUTDIR [--quick] [--only 1,2] [--baseline PROGRAM]: the evidence report (CSV, PNG, REPORT.md)", &benchReport);
}  // namespace

}  // namespace mfem::bench::report
