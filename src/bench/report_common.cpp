#include "bench/report_common.h"

#include "mesh/shared_data.h"

#include "mesh/load_mesh.h"
#include "sim/fem/beam_files.h"

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <stdexcept>

namespace mfem::bench::report {

void progress(const Context& ctx, const std::string& message) {
  const int s = int(secondsSince(ctx.start));
  std::fprintf(stderr, "[report %02d:%02d] %s\n", s / 60, s % 60, message.c_str());
  std::fflush(stderr);
}

void writeCsv(const std::filesystem::path& file, const std::vector<std::string>& header,
              const std::vector<std::vector<std::string>>& rows) {
  std::ofstream out(file);
  if (!out) throw std::runtime_error(file.string() + ": cannot open for writing");
  auto writeRow = [&](const std::vector<std::string>& row) {
    for (std::size_t i = 0; i < row.size(); ++i) out << (i ? "," : "") << row[i];
    out << '\n';
  };
  writeRow(header);
  for (std::size_t r = 0; r < rows.size(); ++r) {
    if (rows[r].size() != header.size())
      throw std::runtime_error(file.string() + ":" + std::to_string(r + 2) + ": row has " +
                               std::to_string(rows[r].size()) + " columns, header " +
                               std::to_string(header.size()));
    writeRow(rows[r]);
  }
  if (!out) throw std::runtime_error(file.string() + ": write failed");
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

sim::Settings beamSettings(const Beam& beam, sim::Kernel kernel, double support, double damping) {
  sim::Settings s;
  s.material.E = kBeamE;
  s.material.nu = kBeamNu;
  s.material.density = kBeamDensity;
  s.material.damping = damping;
  s.material.kv = 0.0;
  s.kernel = kernel;
  s.support = support;
  s.dt = 1.0 / 60.0;
  s.substeps = 0;
  s.gravity = {0.0, 0.0, -kBeamGravity};
  s.fixedIndices = beam.fixed;
  return s;
}

const char* modelName(sim::MaterialModel model) {
  switch (model) {
    case sim::MaterialModel::StVK: return "stvk";
    case sim::MaterialModel::NeoHookean: return "neohookean";
    case sim::MaterialModel::Corotated: return "corotated";
  }
  return "?";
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
