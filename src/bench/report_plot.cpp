#include "bench/report_plot.h"

#include "bench/report_canvas.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <stdexcept>

namespace mfem::bench::report {
namespace {

constexpr int kWidth = 1000, kHeight = 700;
constexpr double kLeft = 115, kRight = 30, kTop = 50, kBottomGap = 70, kFooterLine = 15;
constexpr double kTextScale = 2.0, kSmallScale = 1.4;
const Rgb kBlack{0, 0, 0}, kGrid{225, 225, 225}, kWhite{255, 255, 255}, kGrey{90, 90, 90};
const Rgb kPalette[] = {{31, 119, 180}, {214, 39, 40}, {44, 160, 44}, {255, 127, 14},
                        {148, 103, 189}, {140, 86, 75}, {227, 119, 194}, {23, 190, 207}};

struct Axis {
  double lo = 0, hi = 1;
  bool log = true;
  double map(double v) const { return log ? std::log10(v) : v; }
  double fraction(double v) const { return (map(v) - map(lo)) / (map(hi) - map(lo)); }
};

bool drawable(double v, bool log) { return std::isfinite(v) && (!log || v > 0.0); }

// Data range of the drawable points, padded by 5% of the span (a factor on log axes).
Axis makeAxis(const Plot& plot, bool isX) {
  const bool log = isX ? plot.logX : plot.logY;
  double lo = std::numeric_limits<double>::infinity(), hi = -lo;
  for (const auto& s : plot.series)
    for (std::size_t i = 0; i < s.x.size() && i < s.y.size(); ++i)
      if (drawable(s.x[i], plot.logX) && drawable(s.y[i], plot.logY)) {
        lo = std::min(lo, isX ? s.x[i] : s.y[i]);
        hi = std::max(hi, isX ? s.x[i] : s.y[i]);
      }
  if (!(lo <= hi)) return {0, 0, log};
  Axis a{lo, hi, log};
  if (log) {
    const double span = std::max(std::log10(hi / lo), 0.3);
    const double mid = 0.5 * (std::log10(hi) + std::log10(lo));
    a.lo = std::pow(10.0, mid - 0.55 * span);
    a.hi = std::pow(10.0, mid + 0.55 * span);
  } else {
    const double span = hi > lo ? hi - lo : std::max(std::abs(hi), 1.0);
    a.lo = lo - 0.05 * span;
    a.hi = hi + 0.05 * span;
  }
  return a;
}

std::string tickLabel(double v, bool log) {
  char text[32];
  if (log) {
    const double e = std::floor(std::log10(v) + 1e-9);
    const double m = v / std::pow(10.0, e);
    if (e >= -3 && e <= 4) std::snprintf(text, sizeof text, "%g", v);
    else if (std::abs(m - 1.0) < 1e-6) std::snprintf(text, sizeof text, "1e%d", int(e));
    else std::snprintf(text, sizeof text, "%ge%d", std::round(m * 10) / 10, int(e));
  } else {
    std::snprintf(text, sizeof text, "%g", std::abs(v) < 1e-12 ? 0.0 : v);
  }
  return text;
}

// Major ticks (labelled) and minor ticks (unlabelled) inside [lo, hi].
void ticks(const Axis& a, std::vector<double>& major, std::vector<double>& minor) {
  if (a.log) {
    const int e0 = int(std::floor(std::log10(a.lo))), e1 = int(std::ceil(std::log10(a.hi)));
    const bool fewDecades = e1 - e0 <= 2;
    const int stride = std::max(1, (e1 - e0) / 8);
    for (int e = e0; e <= e1; ++e)
      for (int m = 1; m <= 9; ++m) {
        const double v = m * std::pow(10.0, e);
        if (v < a.lo || v > a.hi) continue;
        const bool isMajor = (m == 1 && (e - e0) % stride == 0) || (fewDecades && (m == 2 || m == 5));
        (isMajor ? major : minor).push_back(v);
      }
    return;
  }
  const double raw = (a.hi - a.lo) / 6.0, p = std::pow(10.0, std::floor(std::log10(raw)));
  const double step = raw / p < 2 ? 2 * p : raw / p < 5 ? 5 * p : 10 * p;
  for (double v = std::ceil(a.lo / step) * step; v <= a.hi; v += step) major.push_back(v);
}

struct Frame {
  Axis x, y;
  double left, right, top, bottom;
  double px(double v) const { return left + x.fraction(v) * (right - left); }
  double py(double v) const { return bottom - y.fraction(v) * (bottom - top); }
};

void drawAxes(Canvas& c, const Frame& f, const Plot& plot) {
  std::vector<double> major, minor;
  ticks(f.x, major, minor);
  for (double v : minor) c.line(f.px(v), f.top, f.px(v), f.bottom, kGrid);
  for (double v : major) {
    c.line(f.px(v), f.top, f.px(v), f.bottom, kGrid, 1.5);
    c.line(f.px(v), f.bottom, f.px(v), f.bottom + 6, kBlack, 2);
    const std::string label = tickLabel(v, f.x.log);
    c.text(f.px(v) - Canvas::textWidth(label, kTextScale) / 2, f.bottom + 10, label, kTextScale, kBlack);
  }
  major.clear();
  minor.clear();
  ticks(f.y, major, minor);
  for (double v : minor) c.line(f.left, f.py(v), f.right, f.py(v), kGrid);
  for (double v : major) {
    c.line(f.left, f.py(v), f.right, f.py(v), kGrid, 1.5);
    c.line(f.left - 6, f.py(v), f.left, f.py(v), kBlack, 2);
    const std::string label = tickLabel(v, f.y.log);
    c.text(f.left - 10 - Canvas::textWidth(label, kTextScale), f.py(v) - 7, label, kTextScale, kBlack);
  }
  c.line(f.left, f.top, f.left, f.bottom, kBlack, 2);
  c.line(f.left, f.bottom, f.right, f.bottom, kBlack, 2);
  c.line(f.right, f.top, f.right, f.bottom, kBlack, 1);
  c.line(f.left, f.top, f.right, f.top, kBlack, 1);
  const double xw = Canvas::textWidth(plot.xLabel, kTextScale);
  c.text((f.left + f.right - xw) / 2, f.bottom + 32, plot.xLabel, kTextScale, kBlack);
  const double yw = Canvas::textWidth(plot.yLabel, kTextScale);
  c.text(8, (f.top + f.bottom + yw) / 2, plot.yLabel, kTextScale, kBlack, true);
  c.text(f.left, 16, plot.title, kTextScale, kBlack);
}

void drawSeries(Canvas& c, const Frame& f, const Plot& plot, std::size_t index) {
  const Series& s = plot.series[index];
  const Rgb colour = kPalette[index % std::size(kPalette)];
  bool havePrevious = false;
  double qx = 0, qy = 0, travelled = 0;
  for (std::size_t i = 0; i < s.x.size() && i < s.y.size(); ++i) {
    if (!drawable(s.x[i], plot.logX) || !drawable(s.y[i], plot.logY)) continue;
    const double px = f.px(s.x[i]), py = f.py(s.y[i]);
    if (s.line && havePrevious) travelled += c.line(qx, qy, px, py, colour, 2.5, s.dashed ? 8.0 : 0.0, travelled);
    if (s.markers) c.marker(px, py, 5.0, int(index), colour);
    havePrevious = true;
    qx = px;
    qy = py;
  }
}

struct Box {
  double x0, y0, x1, y1;
  bool contains(double x, double y, double margin) const {
    return x >= x0 - margin && x <= x1 + margin && y >= y0 - margin && y <= y1 + margin;
  }
};

Box legendBox(const Frame& f, LegendCorner corner, double w, double h) {
  constexpr double kInset = 10;  // px between the legend and the axes frame
  const bool left = corner == LegendCorner::TopLeft || corner == LegendCorner::BottomLeft;
  const bool bottom = corner == LegendCorner::BottomLeft || corner == LegendCorner::BottomRight;
  const double x0 = left ? f.left + kInset : f.right - w - kInset, y0 = bottom ? f.bottom - h - kInset : f.top + kInset;
  return {x0, y0, x0 + w, y0 + h};
}

// How much of the data a legend box would hide: 20 per marker, 1 per 3 px of line under it.
double coverage(const Frame& f, const Plot& plot, const Box& box) {
  constexpr double kMarkerWeight = 20, kLineStep = 3, kMarkerMargin = 6;
  double hidden = 0;
  for (const auto& s : plot.series) {
    bool havePrevious = false;
    double qx = 0, qy = 0;
    for (std::size_t i = 0; i < s.x.size() && i < s.y.size(); ++i) {
      if (!drawable(s.x[i], plot.logX) || !drawable(s.y[i], plot.logY)) continue;
      const double px = f.px(s.x[i]), py = f.py(s.y[i]);
      if (s.markers && box.contains(px, py, kMarkerMargin)) hidden += kMarkerWeight;
      if (s.line && havePrevious) {
        const int n = std::max(1, int(std::hypot(px - qx, py - qy) / kLineStep));
        for (int k = 0; k <= n; ++k)
          if (box.contains(qx + (px - qx) * k / n, qy + (py - qy) * k / n, 1.0)) hidden += 1;
      }
      havePrevious = true;
      qx = px;
      qy = py;
    }
  }
  return hidden;
}

void drawLegend(Canvas& c, const Frame& f, const Plot& plot) {
  double width = 0;
  for (const auto& s : plot.series) width = std::max(width, Canvas::textWidth(s.label, kSmallScale));
  const double rowH = 16, boxW = width + 50, boxH = rowH * double(plot.series.size()) + 8;
  Box box = legendBox(f, plot.legend == LegendCorner::Auto ? LegendCorner::TopRight : plot.legend, boxW, boxH);
  if (plot.legend == LegendCorner::Auto) {
    double best = coverage(f, plot, box);
    for (LegendCorner corner : {LegendCorner::TopLeft, LegendCorner::BottomRight, LegendCorner::BottomLeft}) {
      const Box candidate = legendBox(f, corner, boxW, boxH);
      const double hidden = coverage(f, plot, candidate);
      if (hidden < best) best = hidden, box = candidate;
    }
  }
  const double x0 = box.x0, y0 = box.y0;
  c.fillRect(x0, y0, x0 + boxW, y0 + boxH, kWhite);
  c.line(x0, y0, x0 + boxW, y0, kGrey);
  c.line(x0, y0 + boxH, x0 + boxW, y0 + boxH, kGrey);
  c.line(x0, y0, x0, y0 + boxH, kGrey);
  c.line(x0 + boxW, y0, x0 + boxW, y0 + boxH, kGrey);
  for (std::size_t i = 0; i < plot.series.size(); ++i) {
    const Rgb colour = kPalette[i % std::size(kPalette)];
    const double y = y0 + 4 + rowH * double(i) + rowH / 2;
    const Series& s = plot.series[i];
    if (s.line) c.line(x0 + 6, y, x0 + 34, y, colour, 2.5, s.dashed ? 6.0 : 0.0);
    if (s.markers) c.marker(x0 + 20, y, 5.0, int(i), colour);
    c.text(x0 + 42, y - 5, s.label, kSmallScale, kBlack);
  }
}

}  // namespace

void writePlot(const std::filesystem::path& file, const Plot& plot) {
  Frame f{makeAxis(plot, true), makeAxis(plot, false), kLeft, kWidth - kRight, kTop,
          kHeight - kBottomGap - kFooterLine * double(plot.footer.size())};
  if (!(f.x.hi > f.x.lo) || !(f.y.hi > f.y.lo))
    throw std::runtime_error(file.string() + ": plot '" + plot.title + "' has no drawable point");
  Canvas canvas(kWidth, kHeight, kWhite);
  drawAxes(canvas, f, plot);
  for (std::size_t i = 0; i < plot.series.size(); ++i) drawSeries(canvas, f, plot, i);
  drawLegend(canvas, f, plot);
  for (std::size_t i = 0; i < plot.footer.size(); ++i)
    canvas.text(10, f.bottom + 52 + kFooterLine * double(i), plot.footer[i], kSmallScale, kGrey);
  canvas.writePng(file);
}

}  // namespace mfem::bench::report
