#pragma once
// A tiny self-contained PNG line plotter for the evidence report (no gnuplot, no GL): linear or
// log axes with labelled ticks, lines and markers per series, a legend, a title and footer lines
// (machine, settings, command). Text is drawn with stb_easy_font's bitmap strokes; the file is
// written with stb_image_write (compiled static in report_plot.cpp, so it never clashes with the
// render library's copy).
#include <filesystem>
#include <string>
#include <vector>

namespace mfem::bench::report {

struct Series {
  std::string label;        // legend text
  std::vector<double> x, y; // same length; points with a non-finite or (on log axes) <= 0 value are skipped
  bool line = true;         // connect consecutive points in the order given
  bool markers = true;      // draw a marker at each point
  bool dashed = false;      // dashed line (references, estimates)
};

// Where the legend goes inside the axes. Auto: the first of top right, top left, bottom right,
// bottom left that covers the fewest markers and line pixels (markers weigh more than lines).
enum class LegendCorner { Auto, TopRight, TopLeft, BottomRight, BottomLeft };

struct Plot {
  std::string title;
  std::string xLabel, yLabel;
  bool logX = true, logY = true;
  std::vector<std::string> footer;  // small lines under the axes: machine, settings, command
  std::vector<Series> series;
  LegendCorner legend = LegendCorner::Auto;
};

// Writes a 1000 x 700 RGB PNG. Axis ranges cover every drawable point (padded). Throws
// std::runtime_error naming the file when no series has a drawable point or the file cannot be written.
void writePlot(const std::filesystem::path& file, const Plot& plot);

}  // namespace mfem::bench::report
