#include "render/transfer_function.h"

#include <algorithm>
#include <cmath>
#include <fstream>
#include <sstream>

namespace mfem::render {

glm::vec4 TransferFunction::sample(float s) const {
  const float x = std::clamp(s, 0.0f, 1.0f) * float(kSize - 1);
  const int i = std::min(int(x), kSize - 2);
  const float f = x - float(i);
  return table[std::size_t(i)] * (1.0f - f) + table[std::size_t(i + 1)] * f;
}

TransferFunction TransferFunction::fromControlPoints(std::vector<ControlPoint> points) {
  if (points.empty()) throw std::invalid_argument("transfer function: no control points");
  for (const ControlPoint& p : points) {
    const bool inRange = p.s >= 0.0f && p.s <= 1.0f && glm::all(glm::greaterThanEqual(p.rgba, glm::vec4(0))) &&
                         glm::all(glm::lessThanEqual(p.rgba, glm::vec4(1)));
    if (!inRange) throw std::invalid_argument("transfer function: control point outside [0, 1]");
  }
  std::stable_sort(points.begin(), points.end(),
                   [](const ControlPoint& a, const ControlPoint& b) { return a.s < b.s; });
  TransferFunction tf;
  std::size_t k = 0;
  for (int i = 0; i < kSize; ++i) {
    const float s = float(i) / float(kSize - 1);
    while (k + 1 < points.size() && points[k + 1].s <= s) ++k;
    if (s <= points.front().s || k + 1 == points.size()) {
      tf.table[std::size_t(i)] = s <= points.front().s ? points.front().rgba : points.back().rgba;
      continue;
    }
    const ControlPoint& a = points[k];
    const ControlPoint& b = points[k + 1];
    const float f = b.s > a.s ? (s - a.s) / (b.s - a.s) : 1.0f;
    tf.table[std::size_t(i)] = a.rgba * (1.0f - f) + b.rgba * f;
  }
  return tf;
}

TransferFunction preset(TransferPreset which) {
  switch (which) {
    case TransferPreset::Tissue:
      return TransferFunction::fromControlPoints({{0.0f, {0.95f, 0.66f, 0.58f, 0.45f}},
                                                  {0.15f, {0.82f, 0.36f, 0.30f, 0.65f}},
                                                  {0.5f, {0.60f, 0.16f, 0.14f, 0.85f}},
                                                  {1.0f, {0.40f, 0.06f, 0.06f, 1.0f}}});
    case TransferPreset::Rainbow:
      return TransferFunction::fromControlPoints({{0.0f, {0.1f, 0.2f, 1.0f, 0.35f}},
                                                  {0.25f, {0.0f, 0.9f, 1.0f, 0.5f}},
                                                  {0.5f, {0.1f, 0.9f, 0.1f, 0.65f}},
                                                  {0.75f, {1.0f, 0.9f, 0.0f, 0.8f}},
                                                  {1.0f, {1.0f, 0.1f, 0.0f, 1.0f}}});
    case TransferPreset::Grayscale:
      return TransferFunction::fromControlPoints({{0.0f, {0, 0, 0, 0}}, {1.0f, {1, 1, 1, 1}}});
    case TransferPreset::Stress:
      return TransferFunction::fromControlPoints({{0.0f, {0.88f, 0.66f, 0.60f, 0.4f}},
                                                  {0.3f, {1.0f, 0.85f, 0.25f, 0.5f}},
                                                  {0.6f, {1.0f, 0.45f, 0.05f, 0.8f}},
                                                  {1.0f, {0.85f, 0.0f, 0.0f, 1.0f}}});
  }
  throw std::invalid_argument("transfer function: unknown preset");
}

const char* presetName(TransferPreset which) {
  switch (which) {
    case TransferPreset::Tissue: return "tissue";
    case TransferPreset::Rainbow: return "rainbow";
    case TransferPreset::Grayscale: return "grayscale";
    case TransferPreset::Stress: return "stress";
  }
  return "?";
}

namespace {

// Next non-blank, non-comment line; false at end of file.
bool nextLine(std::istream& in, std::string& line, int& number) {
  while (std::getline(in, line)) {
    ++number;
    const auto first = line.find_first_not_of(" \t\r");
    if (first != std::string::npos && line[first] != '#') return true;
  }
  return false;
}

}  // namespace

TransferFunction loadTransferFunction(const std::filesystem::path& file) {
  std::ifstream in(file);
  const std::string name = file.string();
  if (!in) throw TransferFunctionError(name + ":0: cannot open transfer function file");
  auto fail = [&](int line, const std::string& why) {
    return TransferFunctionError(name + ":" + std::to_string(line) + ": " + why);
  };
  std::string line;
  int number = 0;
  if (!nextLine(in, line, number)) throw fail(number, "empty file, expected the count 256");
  std::istringstream head(line);
  int count = 0;
  std::string extra;
  if (!(head >> count) || (head >> extra) || count != TransferFunction::kSize)
    throw fail(number, "expected the count 256, got '" + line + "'");
  TransferFunction tf;
  for (int row = 0; row < TransferFunction::kSize; ++row) {
    if (!nextLine(in, line, number))
      throw fail(number, "expected 256 rows, file ends after " + std::to_string(row));
    std::istringstream values(line);
    glm::vec4 v;
    if (!(values >> v.r >> v.g >> v.b >> v.a) || (values >> extra))
      throw fail(number, "expected four numbers 'r g b a', got '" + line + "'");
    for (int c = 0; c < 4; ++c)
      if (!std::isfinite(v[c]) || v[c] < 0.0f || v[c] > 1.0f)
        throw fail(number, "value " + std::to_string(v[c]) + " outside [0, 1]");
    tf.table[std::size_t(row)] = v;
  }
  if (nextLine(in, line, number)) throw fail(number, "more than 256 rows");
  return tf;
}

}  // namespace mfem::render
