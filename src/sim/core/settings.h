#pragma once
// Settings: everything the user (scene file, command line, UI) can choose about one simulation.
// Plain data, no GL, SI units throughout (m, kg, s, Pa). The UI writes this struct; solvers read it.
// Defaults follow docs/DESIGN.md section 6 (a soft-tissue material, frame step 1/60 s, automatic substeps).
#include "sim/core/material_model.h"

#include <glm/glm.hpp>

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

namespace mfem::sim {

// MLS weight kernel W(r, h), s = r / h, zero for s >= 1 (see elasticity.h for the formulas).
enum class Kernel { Normal, Spiky, Blobby };

// How the nodal integration's MLS vectors are built (docs/DESIGN.md section 2, Integration
// correction): Nodal is the paper's d_ij = A_i^-1 x_ij w_ij; Consistent adds the smallest
// correction that keeps every stencil exact for linear fields and makes the nodal sums integrate
// every constant gradient exactly (sim/core/integration_correction.h).
enum class Integration { Nodal, Consistent };


struct Material {
  double E = 2.0e4;         // Young's modulus, Pa (> 0)
  double nu = 0.45;         // Poisson's ratio, in [0, 0.5)
  double density = 1060.0;  // rho, kg/m^3 (> 0)
  double damping = 2.0;     // mass-proportional damping c, 1/s (>= 0): a_damp = -c v
  double kv = 0.0;          // volume-conservation stiffness k_v, Pa (>= 0), Müller et al. 2004 Eq. 11
  // Tet stabilisation coefficient c (>= 0; 0 = the paper's formulation): the energy
  // c mu sum_t V_t |F_t - mean of the corners' MLS F|^2 over the render tets (k = 2 c mu), which removes the
  // near-zero-energy modes of nodal integration (sim/core/point_response.h, docs/DESIGN.md section 2).
  // Its accuracy per mesh: docs/report/REPORT.md sections 1 (beams) and 6 (organs).
  double stabilization = 0.4;
  // The stress model; switching it keeps the state (same points and neighbourhoods: sim::needsRestart).
  MaterialModel model = MaterialModel::StVK;
  bool operator==(const Material&) const = default;
};

// Lamé parameters of a material: lambda = E nu / ((1+nu)(1-2nu)), mu = E / (2(1+nu)), Pa.
double lameLambda(const Material& m);
double lameMu(const Material& m);
// P-wave modulus lambda + 2 mu + kv, Pa. The volume term 1/2 kv V (det F - 1)^2 linearises to
// 1/2 kv V tr(eps)^2, i.e. it adds kv to the bulk modulus (and so to lambda).
double pWaveModulus(const Material& m);
// P-wave speed c_p = sqrt(pWaveModulus / rho), m/s: the speed the CFL estimate uses.
double pWaveSpeed(const Material& m);

// How the automatic substep count is found (sim::stableDt below).
enum class SubstepRule {
  Spectral,   // from omega_max of the discretised system at rest (core::RestSpectrum): the default
  Geometric,  // C * a / c_p from the smallest neighbour spacing a: the fallback, for comparison
};

// Grab radius of both solvers' picking around the mouse ray, in mean tet edges: generous, so a
// click on the silhouette grabs, while a press farther from the body grabs nothing.
inline constexpr double kPickRadius = 2.0;

// A per-point scalar of the solvers' strain pass that the renderer can show.
enum class PointScalar {
  StrainEnergy,  // strain energy density incl. the kv term, J/m^3
  VonMises,      // von Mises of the model's stress (elasticity.h PointResponse::stress), Pa
  DetF,          // det F, 1 (volume ratio)
};

// Axis-aligned box in the mesh's REST coordinates (m); min <= max componentwise.
struct Box {
  glm::dvec3 min{0.0};
  glm::dvec3 max{0.0};
  bool operator==(const Box&) const = default;
};

// Horizontal floor plane y = y (world, m). Tangential friction is Coulomb-like: the tangential
// velocity is reduced by friction * |normal velocity removed|, never reversed. friction >= 0.
struct Floor {
  double y = 0.0;
  double friction = 0.5;
  bool operator==(const Floor&) const = default;
};

// Static sphere obstacle (world, m), frictionless; radius > 0.
struct Sphere {
  glm::dvec3 center{0.0};
  double radius = 0.1;
  bool operator==(const Sphere&) const = default;
};

struct Settings {
  Material material;
  Kernel kernel = Kernel::Normal;
  // Support radius h as a multiple of the mean tet edge length of the mesh (docs/DESIGN.md section 6's
  // 2.0, and why). On the 5-tets-per-cube beam the mean edge is 1.25 lattice spacings, so h = 2.5 spacings:
  // 41 neighbours per point on average (80 inside, 19 at a corner), and no point needs its h grown
  // (a lattice at 2.0 grows none: Precompute.SmallSupportGrowsForConditioning). 2.0 buys stability
  // margin; 1.5 (17 neighbours per point) is the faster choice on regular meshes.
  double support = 2.0;
  Integration integration = Integration::Nodal;  // a change redoes the precompute (needsPrecompute)
  double dt = 1.0 / 60.0;  // frame step, s (> 0)
  int substeps = 0;        // substeps per frame; 0 = automatic: ceil(dt / stable dt)
  glm::dvec3 gravity{0.0, -9.81, 0.0};  // m/s^2, world frame
  std::vector<Box> fixed;                  // points whose rest position lies in any box are fixed
  std::vector<std::uint32_t> fixedIndices; // further fixed points by index (must be < #points)
  std::optional<Floor> floor;              // absent: no floor
  std::optional<Sphere> sphere;            // absent: no sphere
  bool drag = false;                       // mouse dragging enabled
  // Drag spring, 1/s^2. The grabbed point p and its neighbours j (weights w_j = W(|X_j - X_p|, h_p)
  // / W(0, h_p), w_p = 1) feel a_j = dragStiffness * w_j * (target + o - c), c = sum w m x / sum w m
  // their weighted centroid and o = c - x_p at the grab (so nothing jumps when it starts). This is
  // the gradient of 1/2 k M_w |target + o - c|^2: a conservative spring that can only hold the
  // energy it stores (Drag.SpringIsConservative). (Pulling every neighbour by the grabbed point's own
  // offset, target - x_p, is not conservative: on a soft liver it pumps energy in until points fly at
  // runaway speeds.)
  // 400 1/s^2 is a 20 rad/s (~3 Hz) spring, stiff enough to follow the mouse, stable for any
  // substep below 0.1 s (explicit spring limit dt < 2 / 20 s).
  double dragStiffness = 400.0;
  SubstepRule substepRule = SubstepRule::Spectral;
  // Safety factor of the spectral rule: dt = spectralSafety x the damped leap-frog limit at omega_max
  // (2 / omega_max undamped). The linear limit is exact (RestSpectrum.LanczosBracketsTheDenseLargestEigenvalue,
  // RestSpectrum.PredictedLimitSeparatesStableFromUnstableSteps), but StVK is not linear: a perturbed
  // body's stable step lies below that limit, and 0.8 keeps a margin for it
  // (CpuSolver.UndampedBeamEnergyStaysBoundedAtTheAutomaticDt; docs/report/REPORT.md section 3).
  double spectralSafety = 0.8;
  // Geometric rule's factor C in dt_stable = C * a / c_p (a = smallest neighbour spacing): well below
  // the C the beam stands at either support (docs/DESIGN.md section 6). On a TetGen mesh with a few
  // close points a is far below the typical spacing, so the rule is several times too conservative
  // there (the geometric column of docs/report/REPORT.md section 3).
  double cflSafety = 0.3;
  // Field by field: the app applies settings to a solver only when they differ from its own.
  bool operator==(const Settings&) const = default;
};

// Throws std::invalid_argument naming the field when E <= 0, nu outside [0, 0.5), density <= 0,
// damping < 0, kv < 0, support <= 0, dt <= 0, substeps < 0, cflSafety <= 0, spectralSafety outside
// (0, 1], a box with min > max,
// a sphere radius <= 0 or a floor friction < 0, or any non-finite number. Both solvers call it.
void validateSettings(const Settings& settings);


// Whether going from `before` to `after` redoes the precompute (kernel, support or integration changed). Both
// solvers then restart the body from rest: a deformed state of one discretisation is not a state of
// another. The same positions read with new neighbourhoods have another elastic energy, many times
// higher on a tangled body, which keeps it flailing at runaway speeds.
bool needsPrecompute(const Settings& before, const Settings& after);
// Whether the change restarts the body from rest: a precompute, or a new tet stabilisation
// coefficient. The state of one c is not a state of another either: the saw-tooth modes a beam
// builds at c = 0 hold many times its elastic energy the moment c comes on, and the planned step
// is then unstable.
// material.model is neither: the three models read the same points and neighbourhoods, so a
// switch keeps the state (the energy changes only where the strain is large).
bool needsRestart(const Settings& before, const Settings& after);

// The numerical watchdog's runaway rule, shared by the GPU watchdog (sim/gpu/watchdog.h) and the CPU
// soak: a state is exploding when any speed exceeds ten times the fastest physical speed of the
// scene, the elastic P-wave speed plus free fall across the body plus the drag spring's swing across
// it: 10 (c_p + sqrt(2 |g| D) + sqrt(dragStiffness) D), m/s, D = the rest bounding-box diagonal (m).
// A blow-up grows exponentially past any such bound within a few substeps, while no physical motion
// of the scene comes near it.
double runawaySpeedLimit(const Settings& settings, double restDiagonal);
// The watchdog's cause text: "non-finite position or velocity", "speed above 12.5 m/s", or both.
std::string describeRunaway(bool nonFinite, bool tooFast, double speedLimit);


}  // namespace mfem::sim
