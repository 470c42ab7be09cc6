// Experiment 5: frame rates and scaling, the counterparts of the paper's Table 1 (liver, spx, raptor
// rendered at 1024 x 1024) and Figure 7 (GPU against a multi-core CPU over the point count). The
// measurements are the `render` and `sim` subcommands' own (called through the registry, their
// stdout captured into OUTDIR); this file only puts the paper's numbers beside them and plots.
#include "bench/registry.h"
#include "bench/report_experiments.h"
#include "bench/report_plot.h"
#include "bench/report_table.h"

#include <fcntl.h>
#include <unistd.h>

#include <cmath>
#include <cstdio>
#include <fstream>
#include <sstream>
#include <stdexcept>

namespace mfem::bench::report {
namespace {

// Runs subcommand `name` with `args`, its stdout going to `file`; returns what it printed, or an
// empty string (with *status set) when the subcommand is not built into this binary.
std::string captureSubcommand(const std::string& name, const std::vector<std::string>& args,
                              const std::filesystem::path& file, int* status) {
  const auto it = registry().find(name);
  if (it == registry().end()) {
    *status = -1;
    return {};
  }
  std::fflush(stdout);
  const int saved = dup(STDOUT_FILENO);
  const int fd = open(file.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
  if (saved < 0 || fd < 0) throw std::runtime_error(file.string() + ": cannot capture output");
  dup2(fd, STDOUT_FILENO);
  close(fd);
  try {
    *status = it->second.run(args);
  } catch (...) {
    std::fflush(stdout);
    dup2(saved, STDOUT_FILENO);
    close(saved);
    throw;
  }
  std::fflush(stdout);
  dup2(saved, STDOUT_FILENO);
  close(saved);
  std::ifstream in(file);
  std::ostringstream text;
  text << in.rdbuf();
  return text.str();
}

using ParsedTable = std::vector<std::vector<std::string>>;  // row 0 = header; cells trimmed

// The first Markdown table in `text` (separator row dropped).
ParsedTable parseTable(const std::string& text) {
  ParsedTable t;
  std::istringstream in(text);
  for (std::string line; std::getline(in, line);) {
    if (line.empty() || line[0] != '|') {
      if (!t.empty()) break;
      continue;
    }
    if (line.find("---") != std::string::npos) continue;
    std::vector<std::string> cells;
    std::istringstream row(line.substr(1));
    for (std::string cell; std::getline(row, cell, '|');) {
      const auto a = cell.find_first_not_of(' '), b = cell.find_last_not_of(' ');
      cells.push_back(a == std::string::npos ? "" : cell.substr(a, b - a + 1));
    }
    t.push_back(cells);
  }
  return t;
}

int column(const ParsedTable& t, const std::string& startsWith) {
  if (t.empty()) return -1;
  for (std::size_t c = 0; c < t[0].size(); ++c)
    if (t[0][c].rfind(startsWith, 0) == 0) return int(c);
  return -1;
}

double cellNumber(const ParsedTable& t, std::size_t row, int col) {
  if (col < 0 || row >= t.size() || std::size_t(col) >= t[row].size()) return std::nan("");
  char* end = nullptr;
  const double v = std::strtod(t[row][col].c_str(), &end);
  return end == t[row][col].c_str() ? std::nan("") : v;
}

struct PaperFrameRate {
  const char* mesh;
  const char* paper;
};
constexpr PaperFrameRate kPaperTable1[] = {
    {"liver", "1204 points / 3912 tets: 249-331 fps"}, {"spx", "2896 / 12936: 125-128 fps"}, {"raptor", "19409 tets: 71 fps"}};

std::string renderSection(const Context& ctx) {
  const std::vector<std::string> args = ctx.quick ? std::vector<std::string>{"--size", "256", "--frames", "2"}
                                                  : std::vector<std::string>{"--size", "1024", "--frames", "5"};
  int status = 0;
  const std::string out = captureSubcommand("render", args, ctx.outdir / "frames_render.md", &status);
  std::ostringstream md;
  md << "### Rendering (the paper's Table 1)\n\n";
  if (status == -1) return md.str() + "Not measured: this build has no render library (`meshless-bench render`).\n\n";
  const ParsedTable t = parseTable(out);
  const int wall = column(t, "wall ms"), pts = column(t, "points"), tets = column(t, "tets");
  md << "`meshless-bench render " << args[0] << ' ' << args[1] << ' ' << args[2] << ' ' << args[3]
     << "` (exit " << status << "), full output in `frames_render.md`. Rendering only, static rest mesh.\n\n";
  const auto cell = [&](std::size_t r, int c) { return c >= 0 && std::size_t(c) < t[r].size() ? t[r][c] : "?"; };
  Table ours({{"", "mesh"}, {"", "ours: points / tets"}, {"", "ours: wall ms / frame", Align::Right},
              {"", "ours: fps", Align::Right}, {"", "the paper (Quadro FX 5800, 1024^2, with simulation)"}});
  for (std::size_t r = 1; r < t.size(); ++r) {
    const double ms = cellNumber(t, r, wall);
    std::string paper = "-";
    for (const auto& s : kPaperTable1)
      if (t[r][0] == s.mesh) paper = s.paper;
    ours.add({t[r][0], cell(r, pts) + " / " + cell(r, tets), num(ms, 4), num(1e3 / ms, 3), paper});
  }
  md << ours.markdown();
  md << "\nOur liver is the project's generated organ (the paper's is not public). " << (ctx.quick ? "(--quick renders at 256^2.) " : "")
     << "On Mesa llvmpipe the whole pipeline runs on the 2 CPU cores, so these are software-rendering rates, not a "
        "GPU comparison.\n\n";
  return md.str();
}

void plotScaling(const Context& ctx, const ParsedTable& t) {
  Plot p;
  p.title = "Exp. 5: ms per substep vs points (lattice beams, the paper's Figure 7 counterpart)";
  p.xLabel = "points";
  p.yLabel = "ms per substep";
  const int pts = column(t, "points");
  for (std::size_t c = 1; c < (t.empty() ? 0 : t[0].size()); ++c) {
    const std::string& h = t[0][c];
    if (h.find("ms") == std::string::npos || h.find("GL timer") != std::string::npos) continue;  // llvmpipe: meaningless
    Series s{h + (h.rfind("GPU", 0) == 0 ? " (llvmpipe, software)" : ""), {}, {}, true, true, false};
    for (std::size_t r = 1; r < t.size(); ++r) s.x.push_back(cellNumber(t, r, pts)), s.y.push_back(cellNumber(t, r, int(c)));
    p.series.push_back(s);
  }
  p.footer = footer(ctx, "meshless-bench sim lattices (n x n x 4n, 1 cm, E = 1 MPa); GPU columns ran on Mesa llvmpipe");
  writePlot(ctx.outdir / "scaling.png", p);
}

std::string simSection(const Context& ctx) {
  const std::vector<std::string> args = ctx.quick ? std::vector<std::string>{"--quick"}
                                                  : std::vector<std::string>{"--sizes", "4,6,10,14,29", "--cpu-max", "200000"};
  int status = 0;
  const std::string out = captureSubcommand("sim", args, ctx.outdir / "scaling_sim.md", &status);
  std::ostringstream md;
  md << "### Simulation scaling (the paper's Figure 7)\n\n";
  if (status == -1)
    return md.str() + "Not measured: this build has no GPU solver library, so `meshless-bench sim` is not built.\n\n";
  std::string command = "meshless-bench sim";
  for (const auto& a : args) command += " " + a;
  md << "`" << command << "` (exit " << status << "), its output verbatim:\n\n" << out << "\n";
  const ParsedTable t = parseTable(out);
  if (t.size() > 2) {
    plotScaling(ctx, t);
    md << "![scaling](scaling.png)\n\n";
  }
  md << "The paper (Figure 7): its GPU was up to 3.3x faster than a multi-core CPU for 250 to 10,000 points. Here the "
        "'GPU' columns ran on Mesa llvmpipe, i.e. on the same 2 CPU cores through a software GL driver, so they say "
        "nothing about a GPU; the CPU columns are the real multi-core baseline on this machine. 1,000,000 points: "
     << (ctx.quick ? "not in --quick. " : "not run (the CPU precompute and llvmpipe would take minutes per size here). ")
     << "\n\n";
  return md.str();
}

}  // namespace

std::string framesAndScaling(const Context& ctx) {
  std::string md = "## 5. Frame rates and scaling\n\nMachine: " + ctx.machine + ".\n\n";
  progress(ctx, "exp5 render frame rates");
  md += renderSection(ctx);
  progress(ctx, "exp5 simulation scaling");
  md += simSection(ctx);
  return md;
}

}  // namespace mfem::bench::report
