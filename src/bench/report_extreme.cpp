// Experiment 4: extreme cases for the meshless solvers (the CPU reference and the GPU path), each run
// frame by frame (1/60 s, automatic substeps) under every material model with k_v = 0 and k_v = E:
// finite or not, the largest |det F - 1| over all points and frames, and the time after the
// disturbance until every point's |det F - 1| is back below kRecovered.
#include "bench/either_solver.h"
#include "bench/report_experiments.h"
#include "bench/report_runs.h"
#include "bench/report_table.h"
#include "gl/headless_context.h"
#include "mesh/generate_beam.h"
#include "mesh/load_mesh.h"
#include "sim/scene.h"
#include "sim/core/point_response.h"

#include <algorithm>
#include <cmath>
#include <functional>
#include <limits>
#include <sstream>

namespace mfem::bench::report {
namespace {

// Recovered: every neighbourhood within 10% of its rest volume (and not inverted).
constexpr double kRecovered = 0.1;
constexpr double kBlockSide = 0.25, kBlockE = 1e5;  // m, Pa: a soft 25 cm block, 6^3 points

// One run's material choice: the stress model and the volume term k_v = 0 or k_v = E (Eq. 11).
struct Variant {
  sim::MaterialModel model = sim::MaterialModel::StVK;
  bool kvIsE = false;
  void apply(sim::Settings& s) const {
    s.material.model = model;
    s.material.kv = kvIsE ? s.material.E : 0.0;
  }
};

struct Outcome {
  std::string name, setup;
  Variant variant;
  bool gpu = false;
  bool finite = true;
  double maxDev = 0, finalDev = 0, recoveryS = std::numeric_limits<double>::quiet_NaN();
  bool timed = true;  // false: no disturbance to recover from (recovery not applicable)
  int substeps = 0, maxSubstepsRun = 0;  // planned at the start; the most any frame ran (in-frame re-planning)
  long long substepsRun = 0;               // over the run
  std::size_t unrecovered = 0, inverted = 0, points = 0;  // at the end of the run
  std::size_t foldedTets = 0, maxFoldedTets = 0, tets = 0;   // the folded-mesh meter: at the end, worst frame
  double simS = 0, wallS = 0;
  std::string note;
  double msPerSubstep() const { return substepsRun > 0 ? 1e3 * wallS / double(substepsRun) : 0.0; }
};

// max_i |det F_i - det F_i'| at the current positions, F' the undisturbed run's (`reference`, the
// same body without the disturbance: a body that sags under gravity has det F != 1 at rest) or I
// when there is none; infinity when any F is not finite. `unrecovered` and `inverted` (optional)
// get the number of points with a deviation >= kRecovered and with det F_i < 0.
double maxDetDeviation(const EitherSolver& s, std::size_t* unrecovered = nullptr, std::size_t* inverted = nullptr,
                       const EitherSolver* reference = nullptr) {
  const auto& d = s.pointData();
  const auto& x = s.position();
  double worst = 0.0;
  for (std::uint32_t i = 0; i < d.size(); ++i) {
    const double at = reference ? glm::determinant(sim::core::deformationGradient(d, reference->position(), i)) : 1.0;
    const double det = glm::determinant(sim::core::deformationGradient(d, x, i)), dev = std::abs(det - at);
    if (!std::isfinite(dev)) return std::numeric_limits<double>::infinity();
    worst = std::max(worst, dev);
    if (unrecovered && dev >= kRecovered) ++*unrecovered;
    if (inverted && det < 0.0) ++*inverted;
  }
  return worst;
}

// Runs `frames` frames; beforeFrame(f) may disturb the solver; recovery is timed from releaseFrame
// (< 0: not timed). reference (optional): the undisturbed run, stepped alongside, whose det F the
// deviation is measured from.
Outcome simulate(EitherSolver& solver, int frames, int releaseFrame, const std::function<void(int)>& beforeFrame,
                 EitherSolver* reference = nullptr) {
  Outcome o;
  o.gpu = solver.onGpu();
  o.timed = releaseFrame >= 0;
  o.substeps = solver.planned();
  o.points = solver.pointData().size();
  o.tets = solver.pointData().tets.size();
  const auto t0 = std::chrono::steady_clock::now();
  o.maxDev = maxDetDeviation(solver, nullptr, nullptr, reference);
  for (int f = 0; f < frames; ++f) {
    if (beforeFrame) beforeFrame(f);
    const int ran = solver.step();
    if (reference) reference->step();
    o.substepsRun += ran;
    o.maxSubstepsRun = std::max(o.maxSubstepsRun, ran);
    o.simS = (f + 1) * solver.settings().dt;
    o.unrecovered = o.inverted = 0;
    o.finalDev = maxDetDeviation(solver, &o.unrecovered, &o.inverted, reference);
    o.maxDev = std::max(o.maxDev, o.finalDev);
    o.foldedTets = solver.invertedTets();
    o.maxFoldedTets = std::max(o.maxFoldedTets, o.foldedTets);
    if (!std::isfinite(o.finalDev)) {
      o.finite = false;
      break;
    }
    // Recovery: the start of the final stretch of frames with every point recovered.
    if (o.timed && f >= releaseFrame && o.finalDev >= kRecovered) o.recoveryS = std::nan("");
    if (o.timed && f >= releaseFrame && o.finalDev < kRecovered && std::isnan(o.recoveryS))
      o.recoveryS = o.simS - releaseFrame * solver.settings().dt;
  }
  o.wallS = secondsSince(t0);
  return o;
}

sim::Settings blockSettings() {
  sim::Settings s;
  s.material = {kBlockE, 0.3, 1000.0, 2.0, 0.0};
  s.gravity = {0.0, 0.0, 0.0};
  return s;
}

mesh::TetMesh block() { return mesh::generateBeam(6, 6, 6, kBlockSide, kBlockSide, kBlockSide); }

// "25 cm block (216 points), E = 100 kPa, nu = 0.3, damping 2/s", from block() and blockSettings().
std::string blockText() {
  const sim::Material m = blockSettings().material;
  return num(100.0 * kBlockSide) + " cm block (" + std::to_string(block().position.size()) + " points), E = " +
         modulus(m.E) + ", nu = " + num(m.nu) + ", damping " + num(m.damping) + "/s";
}

Outcome dropCase(bool onGpu, int frames, const Variant& v) {
  mesh::TetMesh m = block();
  for (auto& p : m.position) p.y += 1e-3;  // resting just above the floor
  sim::Settings s = blockSettings();
  s.gravity = {0.0, -9.81, 0.0};
  s.floor = sim::Floor{0.0, 0.5};
  v.apply(s);
  EitherSolver solver(onGpu, m, s);
  solver.setState(solver.position(), std::vector<sim::core::Vec3>(m.position.size(), {0.0, -10.0, 0.0}));
  Outcome o = simulate(solver, frames, 0, nullptr);
  o.name = "drop onto the floor at 10 m/s";
  o.setup = blockText() + ", floor friction " + num(s.floor->friction);
  return o;
}

// Start from a deformed state x0 = deform(X) at rest and release it.
Outcome releaseCase(bool onGpu, const std::string& name, const std::string& setup, const Variant& v, int frames,
                    const std::function<sim::core::Vec3(sim::core::Vec3)>& deform) {
  const mesh::TetMesh m = block();
  sim::Settings s = blockSettings();
  v.apply(s);
  EitherSolver solver(onGpu, m, s);
  std::vector<sim::core::Vec3> x = solver.position();
  for (auto& p : x) p = deform(p);
  solver.setState(x, std::vector<sim::core::Vec3>(x.size(), sim::core::Vec3(0.0)));
  Outcome o = simulate(solver, frames, 0, nullptr);
  o.name = name;
  o.setup = setup;
  return o;
}

Outcome dragCase(bool onGpu, const Beam& beam, int frames, int holdFrames, const Variant& v) {
  sim::Settings s = beamSettings(beam, sim::Kernel::Normal, 2.0, 2.0);
  s.drag = true;
  v.apply(s);
  EitherSolver solver(onGpu, beam.mesh, s);
  const sim::core::Vec3 target = beam.mesh.position[beam.tip] + sim::core::Vec3(0.0, 0.0, 2.0 * kBeamLength);
  Outcome o = simulate(solver, frames, holdFrames,
                       [&](int f) { solver.setDrag(beam.tip, target, f < holdFrames); });
  o.name = "tip dragged 2 body lengths in one frame";
  o.setup = beam.name + ", E = " + modulus(s.material.E) + ", nu = " + num(s.material.nu) + ", damping " +
            num(s.material.damping) + "/s; drag target jumps " + num(target.z - beam.mesh.position[beam.tip].z) +
            " m up, held " + num(holdFrames / 60.0) +
            " s, released (recovery timed from the release)";
  const sim::core::Vec3 u = solver.position()[beam.tip] - beam.mesh.position[beam.tip];
  o.note = "tip u_z at the end " + fixed(1e3 * u.z, 2) + " mm";
  return o;
}

// The liver scene as shipped (defaults, c = material.stabilization), its lowest point grabbed and the
// target put 10 cm down and 10 cm sideways (0.43 of the body's diagonal) in one frame, held, released.
Outcome liverDragCase(bool onGpu, int frames, int holdFrames, double stabilization, const Variant& v) {
  const sim::Scene scene = sim::loadScene(std::filesystem::path(MFEM_DATA_DIR) / "scenes" / "liver.json");
  sim::Settings s = scene.settings;
  s.material.stabilization = stabilization;
  v.apply(s);  // the model and k_v are the variant's, whatever liver.json ships
  const mesh::TetMesh mesh = mesh::loadMesh(scene.mesh);
  EitherSolver solver(onGpu, mesh, s), undisturbed(onGpu, mesh, s);  // the liver sags: det F != 1 at rest
  const auto& X = solver.pointData().restPosition;
  const std::uint32_t p = std::uint32_t(std::min_element(X.begin(), X.end(), [](auto& a, auto& b) { return a.y < b.y; }) - X.begin());
  const sim::core::Vec3 target = X[p] + sim::core::Vec3(0.1, -0.1, 0.0);
  Outcome o = simulate(solver, frames, holdFrames, [&](int f) { solver.setDrag(p, f == 0 ? X[p] : target, f < holdFrames); },
                       &undisturbed);
  o.name = "liver scene dragged hard (c = " + num(stabilization) + ")";
  o.setup = "liver.json (E = " + modulus(s.material.E) + ", nu = " + num(s.material.nu) + ", k_drag = " +
            num(s.dragStiffness, 6) + " 1/s^2); its lowest point grabbed, the target 10 cm down and 10 cm "
            "sideways in one frame, held " + num(holdFrames / 60.0) + " s, released";
  return o;
}

Outcome stiffCase(bool onGpu, const Beam& beam, const std::string& name, double E, double nu, int frames, const Variant& v) {
  sim::Settings s = beamSettings(beam, sim::Kernel::Normal, 2.0, 2.0);
  s.material.E = E;
  s.material.nu = nu;
  v.apply(s);
  EitherSolver solver(onGpu, beam.mesh, s);
  Outcome o = simulate(solver, frames, -1, nullptr);
  o.name = name;
  o.setup = beam.name + " cantilever under gravity, E = " + num(E, 2) + ", nu = " + num(nu) + ", damping " +
            num(s.material.damping) + "/s";
  const sim::core::Vec3 u = solver.position()[beam.tip] - beam.mesh.position[beam.tip];
  o.note = "tip u_z at the end " + num(1e3 * u.z, 3) + " mm";
  return o;
}

std::string kvName(const Variant& v) { return v.kvIsE ? "E" : "0"; }

std::string backendName(const Outcome& o) { return o.gpu ? "gpu" : "cpu"; }

// A summary cell: the recovery time, or what is left inverted / folded.
std::string outcomeText(const Outcome& o) {
  if (!o.finite) return "**not finite**";
  if (!o.timed) return "finite, " + std::to_string(o.foldedTets) + " folded";
  if (!std::isnan(o.recoveryS)) return fixed(o.recoveryS, 2) + " s";
  return "no: " + std::to_string(o.inverted) + " inverted, " + std::to_string(o.foldedTets) + " folded";
}

std::string recoveryCell(const Outcome& o) {
  return !o.timed ? std::string("n/a") : std::isnan(o.recoveryS) ? std::string("not within the run") : fixed(o.recoveryS, 3);
}

// extreme_cases.csv and the section's table.
Table table(const std::vector<Outcome>& cases) {
  Table t({{"case"}, {"model"}, {"kv", "k_v"}, {"finite"}, {"max_abs_detF_minus_1", "max abs(det F - 1)", Align::Right},
           {"final_abs_detF_minus_1", "final abs(det F - 1)", Align::Right},
           {"unrecovered_points", "points not recovered at the end", Align::Right},
           {"inverted_points", "of them inverted", Align::Right},
           {"max_folded_tets", "folded render tets (worst frame / end)", Align::Right}, {"final_folded_tets", ""},
           {"recovery_s", "recovery (s)", Align::Right}, {"substeps_per_frame", "substeps / frame (start / most)", Align::Right},
           {"max_substeps_run", ""}, {"substeps_run", ""}, {"ms_per_substep", "ms / substep", Align::Right},
           {"simulated_s", "simulated (s)", Align::Right}, {"wall_s", "wall (s)", Align::Right}, {"", "note"},
           {"backend"}});
  for (const auto& o : cases) {
    const std::string folded = std::to_string(o.maxFoldedTets) + " / " + std::to_string(o.foldedTets) + " of " +
                               std::to_string(o.tets);
    t.add({o.name, modelName(o.variant.model), kvName(o.variant), flagCell(o.finite), rounded(o.maxDev, 3),
           rounded(o.finalDev, 3), {std::to_string(o.unrecovered), std::to_string(o.unrecovered) + " / " + std::to_string(o.points)},
           o.inverted, {std::to_string(o.maxFoldedTets), folded}, o.foldedTets, {num(o.recoveryS), recoveryCell(o)},
           {std::to_string(o.substeps), std::to_string(o.substeps) + " / " + std::to_string(o.maxSubstepsRun)},
           o.maxSubstepsRun, double(o.substepsRun), rounded(o.msPerSubstep(), 3), {num(o.simS), fixed(o.simS, 2)},
           {num(o.wallS), fixed(o.wallS, 1)}, {"", o.note}, backendName(o)});
  }
  return t;
}

// One row per case of one backend, one column per (model, k_v): the recovery time, or what is left
// inverted / folded.
std::string summary(const std::vector<Outcome>& all, const std::vector<Variant>& variants, bool gpu) {
  std::vector<Outcome> cases;
  std::copy_if(all.begin(), all.end(), std::back_inserter(cases), [gpu](const Outcome& o) { return o.gpu == gpu; });
  std::vector<Column> columns = {{"", "case"}};
  for (const auto& v : variants) columns.push_back({"", std::string(modelName(v.model)) + ", k_v = " + kvName(v)});
  Table t(columns);
  std::vector<std::string> names;
  for (const auto& o : cases)
    if (std::find(names.begin(), names.end(), o.name) == names.end()) names.push_back(o.name);
  for (const auto& name : names) {
    std::vector<Cell> row = {name};
    for (const auto& v : variants) {
      const auto it = std::find_if(cases.begin(), cases.end(), [&](const Outcome& o) {
        return o.name == name && o.variant.model == v.model && o.variant.kvIsE == v.kvIsE;
      });
      row.push_back(it == cases.end() ? "-" : outcomeText(*it));
    }
    t.add(row);
  }
  return t.markdown();
}

}  // namespace

std::string extremeCases(const Context& ctx) {
  const int frames = ctx.quick ? 60 : 300, dragFrames = ctx.quick ? 30 : 180, stiffFrames = ctx.quick ? 6 : 30;
  const Beam beam = loadBeam("b20");
  const double c = 0.5 * kBlockSide;
  std::vector<Variant> variants;
  for (sim::MaterialModel m : materialModelList())
    for (bool kvIsE : {false, true}) variants.push_back({m, kvIsE});
  std::vector<Outcome> cases;
  auto add = [&](Outcome o, const Variant& v) {
    o.variant = v;
    progress(ctx, "exp4 " + o.name + " [" + backendName(o) + ", " + modelName(v.model) + ", kv = " + kvName(v) + "]: " + (o.finite ? "finite" : "NOT finite") +
                      ", " + std::to_string(o.inverted) + " inverted at the end, recovery " + recoveryCell(o) + ", " +
                      fixed(o.wallS, 1) + " s");
    cases.push_back(std::move(o));
  };
  const std::string blockSetup = blockText() + ", no gravity, ";
  const auto squeeze = [c](sim::core::Vec3 p) { return sim::core::Vec3(p.x, c + 0.1 * (p.y - c), p.z); };
  const auto fold = [c](sim::core::Vec3 p) { return p.x > c ? sim::core::Vec3(2 * c - p.x, p.y, p.z) : p; };
  gl::HeadlessContext context;  // the GPU path's solver needs a current GL 4.5 context
  for (const bool gpu : {false, true})
    for (const Variant& v : variants) {
      // --quick (CI) runs the cheap block cases for every variant and the beams and the liver at k_v = 0
      // only, on the CPU; on the GPU path the block cases only.
      const bool full = (!ctx.quick || !v.kvIsE) && !(ctx.quick && gpu);
      if (full) add(dragCase(gpu, beam, dragFrames, ctx.quick ? 10 : 30, v), v);
      // The liver runs 4 s after the release: the models with a J term stretch more under the drag than StVK
      // and swing longer, and 2 s leaves their cap-edge points above |det F - 1| = kRecovered.
      const int liverFrames = ctx.quick ? 40 : 300, liverHold = ctx.quick ? 20 : 60;
      if (full) add(liverDragCase(gpu, liverFrames, liverHold, sim::Material{}.stabilization, v), v);
      if (full && v.model == sim::MaterialModel::StVK && !v.kvIsE)  // the paper's formulation as the control
        add(liverDragCase(gpu, liverFrames, liverHold, 0.0, v), v);
      add(dropCase(gpu, frames, v), v);
      add(releaseCase(gpu, "block compressed to 10% of its volume", blockSetup + "y squeezed x0.1 about the centre, released",
                      v, frames, squeeze), v);
      add(releaseCase(gpu, "region initially inverted", blockSetup + "half x > 0.125 folded onto the other (det F = -1)", v,
                      frames, fold), v);
      if (full) add(stiffCase(gpu, beam, "nu = 0.499", kBeamE, 0.499, stiffFrames, v), v);
      if (full) add(stiffCase(gpu, beam, "E = 1e10 Pa", 1e10, kBeamNu, stiffFrames, v), v);
    }
  const Table t = table(cases);
  t.writeCsv(ctx.outdir / "extreme_cases.csv");
  std::ostringstream md;
  md << "## 4. Extreme cases\n\n"
     << "Meshless solvers, the CPU reference and the GPU path (normal kernel, h = 2 x mean edge, frame 1/60 s, automatic "
        "substeps with the CPU's in-frame re-split and the GPU's substep clock), every case under each material model (`material.model`) with the volume term k_v = 0 and k_v = E "
        "(the case's own E). det F is the MLS deformation gradient of every point, evaluated after every frame; 'recovery' is the "
        "time from the release (t = 0 unless said) after which every point keeps |det F - 1| < " << num(kRecovered)
     << " to the end of the run ('not within the run' when the last frame still has points outside); for the liver, which "
        "sags under gravity, |det F - det F'| with F' the same point's in an undisturbed run beside it. 'substeps / frame' is the "
        "plan at the start and the most any frame ran (the GPU path runs its plan's count, its clock shortening the substeps "
        "where the state stiffens within the frame); ms / substep is the wall time over all substeps run (all threads; on "
        "the GPU path including the positions read back after every frame for the meters). On the GPU path times are "
        "frames x 1/60 s: a frame its clock shortened simulates less than that (slow motion), so its recovery is in "
        "the frames a user watches. "
        "The stiff cantilevers run only " << fixed(stiffFrames / 60.0, 2)
     << " s because their substep counts are in the thousands per frame."
     << (ctx.quick ? " --quick: the beam, liver and stiff cases at k_v = 0 only, and on the GPU path the block cases only." : "")
     << "\n\n"
     << "Recovery time per case and variant (or what is left inverted / folded at the end), CPU reference:\n\n"
     << summary(cases, variants, false) << "\n"
     << "GPU path:\n\n"
     << summary(cases, variants, true) << "\n"
     << t.markdown() << "\nData: `extreme_cases.csv`.\n\n";
  return md.str();
}

}  // namespace mfem::bench::report
