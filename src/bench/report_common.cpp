#include "bench/report_common.h"

#include "mesh/shared_data.h"

#include "mesh/load_mesh.h"
#include "mesh/mesh_stats.h"
#include "sim/core/precompute.h"
#include "sim/fem/beam_files.h"
#include "sim/fem/corotated_fem.h"

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <sstream>
#include <stdexcept>
#include <utility>

namespace mfem::bench::report {

void progress(const Context& ctx, const std::string& message) {
  const int s = int(secondsSince(ctx.start));
  std::fprintf(stderr, "[report %02d:%02d] %s\n", s / 60, s % 60, message.c_str());
  std::fflush(stderr);
}

std::string num(double v, int digits) {
  if (std::isnan(v)) return "nan";
  if (std::isinf(v)) return v > 0 ? "inf" : "-inf";
  char text[48];
  std::snprintf(text, sizeof text, "%.*g", digits, v);
  return text;
}

std::string fixed(double v, int decimals) {
  if (!std::isfinite(v)) return num(v);
  char text[48];
  std::snprintf(text, sizeof text, "%.*f", decimals, v);
  return text;
}

void echo(std::string& markdown, const std::string& text) {
  markdown += text;
  std::fputs(text.c_str(), stdout);
  std::fflush(stdout);
}

std::vector<std::string> splitCommas(const std::string& text) {
  std::vector<std::string> items;
  std::stringstream in(text);
  for (std::string item; std::getline(in, item, ',');) items.push_back(item);
  return items;
}

std::vector<double> numberList(const std::string& text) {
  std::vector<double> v;
  for (const std::string& item : splitCommas(text)) v.push_back(std::stod(item));
  return v;
}

std::string signedPercent(double pct) {
  if (!std::isfinite(pct)) return "-";
  return (pct >= 0 ? "+" : "") + fixed(pct, 1) + " %";
}

std::string modulus(double pa) {
  constexpr std::pair<double, const char*> kUnits[] = {{1e9, "GPa"}, {1e6, "MPa"}, {1e3, "kPa"}};
  for (const auto& [scale, unit] : kUnits)
    if (std::abs(pa) >= scale) return num(pa / scale) + " " + unit;
  return num(pa) + " Pa";
}

std::string materialText(const sim::Material& m) {
  return "E = " + modulus(m.E) + ", nu = " + num(m.nu) + ", rho = " + num(m.density) + " kg/m^3";
}

std::string acceleration(const glm::dvec3& g) {
  for (int axis = 0; axis < 3; ++axis)
    if (g[axis] != 0.0 && g[(axis + 1) % 3] == 0.0 && g[(axis + 2) % 3] == 0.0)
      return num(std::abs(g[axis])) + " m/s^2 along " + (g[axis] < 0 ? "-" : "+") + "xyz"[axis];
  return "(" + num(g.x) + ", " + num(g.y) + ", " + num(g.z) + ") m/s^2";
}

std::string clampedPoints(const std::vector<sim::Box>& boxes, const mesh::TetMesh& mesh) {
  if (boxes.empty()) return "no points";
  const mesh::Box bounds = mesh::boundingBox(mesh.position);
  std::string text = "points with ";
  for (std::size_t b = 0; b < boxes.size(); ++b) {
    std::vector<std::string> faces;
    for (int axis = 0; axis < 3; ++axis) {
      const std::string name(1, "xyz"[axis]);
      if (boxes[b].min[axis] > bounds.min[axis]) faces.push_back(name + " >= " + num(boxes[b].min[axis]) + " m");
      if (boxes[b].max[axis] < bounds.max[axis]) faces.push_back(name + " <= " + num(boxes[b].max[axis]) + " m");
    }
    if (faces.empty()) faces.push_back("any position");
    for (std::size_t f = 0; f < faces.size(); ++f) text += (f ? " and " : b ? " or " : "") + faces[f];
  }
  return text;
}

std::vector<std::string> footer(const Context& ctx, const std::string& settings) {
  return {"machine: " + ctx.machine, settings, "made by: " + ctx.command};
}

namespace {

struct BeamReference {
  const char* name;
  double calculixSagMm, calculixF1Hz, linearTetSagMm;
};
// REFERENCE.md, E = 1e8 Pa, nu = 0.3.
constexpr BeamReference kBeamReferences[] = {
    {"b20", 14.680, 5.1007, 7.31}, {"b40", 14.716, 5.0945, 11.66}, {"b80", 14.729, 5.0923, 13.80}};

}  // namespace

Beam loadBeam(const std::string& name) {
  const BeamReference* ref = nullptr;
  for (const auto& r : kBeamReferences)
    if (name == r.name) ref = &r;
  if (!ref) throw std::invalid_argument("unknown beam '" + name + "' (b20, b40 or b80)");
  const std::filesystem::path base = mesh::sharedDataDir() / "beam_benchmark" / name;
  Beam beam;
  beam.name = name;
  beam.mesh = mesh::loadMesh(std::filesystem::path(base).replace_extension(".node"));
  const std::size_t n = beam.mesh.position.size();
  beam.fixed = fem::readVertexList(std::filesystem::path(base).replace_extension(".fix0"), n);
  beam.tip = fem::readTipVertex(std::filesystem::path(base).replace_extension(".tip"), n);
  beam.calculixSagMm = ref->calculixSagMm;
  beam.calculixF1Hz = ref->calculixF1Hz;
  beam.linearTetSagMm = ref->linearTetSagMm;
  return beam;
}

sim::Material beamMaterial() {
  sim::Material m;
  m.E = kBeamE;
  m.nu = kBeamNu;
  m.density = kBeamDensity;
  m.damping = 0.0;
  m.kv = 0.0;
  return m;
}

sim::Settings beamSettleSettings(const Beam& beam, sim::Kernel kernel, double support) {
  constexpr double kPi = 3.14159265358979323846;
  return beamSettings(beam, kernel, support, 2.0 * 2.0 * kPi * beam.calculixF1Hz);
}

sim::Settings beamSettings(const Beam& beam, sim::Kernel kernel, double support, double damping) {
  sim::Settings s;
  s.material = beamMaterial();
  s.material.damping = damping;
  s.kernel = kernel;
  s.support = support;
  s.dt = 1.0 / 60.0;
  s.substeps = 0;
  s.gravity = {0.0, 0.0, -kBeamGravity};
  s.fixedIndices = beam.fixed;
  return s;
}

fem::Material femMaterial(const sim::Material& material) {
  fem::Material m;
  m.youngModulus = material.E;
  m.poissonRatio = material.nu;
  m.density = material.density;
  return m;
}

std::vector<std::uint8_t> fixedFlags(const mesh::TetMesh& mesh, const sim::Settings& settings) {
  return sim::core::fixedPoints(sim::core::initPointData(mesh, settings.kernel, settings.support), settings);
}

std::vector<std::uint32_t> fixedIndices(const std::vector<std::uint8_t>& flags) {
  std::vector<std::uint32_t> indices;
  for (std::uint32_t i = 0; i < flags.size(); ++i)
    if (flags[i]) indices.push_back(i);
  return indices;
}

const char* modelName(sim::MaterialModel model) { return sim::info(model).key; }

std::vector<sim::MaterialModel> materialModelList() {
  std::vector<sim::MaterialModel> models;
  for (const sim::MaterialModelInfo& row : sim::materialModels()) models.push_back(row.model);
  return models;
}

std::string otherModelLabels() {
  std::vector<std::string> labels;
  for (const sim::MaterialModelInfo& row : sim::materialModels())
    if (row.model != sim::MaterialModel::StVK) labels.push_back(row.label);
  std::string text;
  for (std::size_t i = 0; i < labels.size(); ++i)
    text += (i == 0 ? "" : i + 1 == labels.size() ? " and " : ", ") + labels[i];
  return text;
}

const char* kernelName(sim::Kernel kernel) {
  switch (kernel) {
    case sim::Kernel::Normal: return "normal";
    case sim::Kernel::Spiky: return "spiky";
    case sim::Kernel::Blobby: return "blobby";
  }
  return "?";
}

double secondsSince(std::chrono::steady_clock::time_point t0) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

}  // namespace mfem::bench::report
