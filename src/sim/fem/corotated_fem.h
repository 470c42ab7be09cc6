#pragma once
// CorotatedFem: the conventional baseline the meshless solver is compared against.
// Linear tetrahedral FEM with per-element rotation from the polar decomposition and stiffness
// warping (Müller & Gross 2004, "Interactive Virtual Materials"), CPU, double precision.
//
// State: #V positions and velocities, flat Eigen vectors of length 3 #V laid out
// [x0 y0 z0 x1 y1 z1 ...], metres and m/s, deformed (world) frame. Mass is lumped:
// m_i = rho sum_{tets t containing i} vol_t / 4 (total mass exact). Fixed vertices stay at their rest
// positions with zero velocity. External force is gravity only: f_i = m_i g.
// Each implicit step (and each static iteration) linearises about the rotations at the start of the
// step, R_e fixed (one Newton step with warped stiffness K' = R K R^T, as in Müller & Gross 2004
// and Vega FEM's implicit backward Euler), and solves one sparse SPD system on the free DOFs with a
// preconditioned conjugate gradient (Eigen::ConjugateGradient). Single-threaded.
#include "mesh/tet_mesh.h"
#include "sim/fem/sparse_assembly.h"
#include "sim/fem/tet_element.h"

#include <Eigen/Core>
#include <Eigen/SparseCore>
#include <glm/glm.hpp>

#include <cstdint>
#include <vector>

namespace mfem::fem {

struct Material {
  double youngModulus = 1e8;     // E, Pa (> 0)
  double poissonRatio = 0.3;     // nu, -1 < nu < 0.5
  double density = 1000.0;       // rho, kg/m^3 (> 0)
  double rayleighMass = 0.0;     // alpha, 1/s: C = alpha M + beta K' (>= 0)
  double rayleighStiffness = 0.0;  // beta, s (>= 0)
};

enum class Integrator {
  BackwardEuler,  // implicit Euler: (M + dt C + dt^2 K') dv = dt (f(x_n) - C v_n - dt K' v_n), x += dt v
  Newmark,        // average acceleration, beta = 1/4, gamma = 1/2 (undamped: no numerical damping)
};

enum class Preconditioner { Jacobi, IncompleteCholesky };

struct SolverOptions {
  Preconditioner preconditioner = Preconditioner::Jacobi;
  double cgTolerance = 1e-8;          // CG relative residual |r| / |b| for time steps
  int cgMaxIterations = 20000;        // per linear solve
  double staticCgTolerance = 1e-10;   // CG relative residual for static iterations
  // static: stop when |f_int + f_ext| <= tol |f_ext| (free DOFs). Round-off puts a floor of about
  // 1e-16 |K'| |x| / |f_ext| under the residual (~3e-8 for the bar with E = 1e10), so not much lower.
  double staticTolerance = 1e-6;
  int staticMaxIterations = 50;       // static: most fixed-point (re-rotation) iterations
  // Linear solves per time step. 1 (default) = one Newton step about the start-of-step rotations, the
  // classic stiffness-warping scheme. More re-assemble at the end-of-step iterate (re-rotating) and
  // solve for a correction until |correction| <= stepTolerance |unknown|; this makes Newmark solve its
  // nonlinear step, which the lagged rotations of a single solve do not (docs/DESIGN.md, the FEM baseline).
  int stepIterations = 1;
  double stepTolerance = 1e-6;
};

struct StaticResult {
  int iterations = 0;        // outer (re-rotation) iterations done
  int cgIterations = 0;      // summed over all iterations
  double relativeResidual = 0.0;  // |f_int + f_ext| / |f_ext| on the free DOFs at the end
  bool converged = false;
};

// Work counters, cumulative since construction (or resetCounters()).
struct Counters {
  long steps = 0;
  long cgIterations = 0;      // all linear solves, static included
  int lastCgIterations = 0;   // the latest linear solve
  int lastStepIterations = 0;  // linear solves in the latest step()
  double lastCgError = 0.0;   // its relative residual as Eigen reports it
  double assemblyMs = 0.0;    // rotations, forces, warped stiffness
  double solveMs = 0.0;       // preconditioner setup + CG
  double lastStepMs = 0.0;    // wall time of the latest step() or solveStatic()
};

class CorotatedFem {
 public:
  // mesh: rest positions and positively oriented tets (see TetMesh). fixed: vertex indices (any order,
  // duplicates allowed). gravity: m/s^2, world frame. Throws std::invalid_argument for a bad material,
  // a fixed index >= #V, a degenerate tet or a vertex without tets (zero mass).
  CorotatedFem(const mesh::TetMesh& mesh, const Material& material, const std::vector<std::uint32_t>& fixed,
               const glm::dvec3& gravity, const SolverOptions& options = {});

  // Equilibrium f_int(x) + m g = 0 from the current positions: repeat {R_e from x; solve K'(x) dx = r(x);
  // x += dx} until the relative residual is below options.staticTolerance. Velocities are zeroed.
  StaticResult solveStatic();

  // One implicit step of dt seconds (> 0, else std::invalid_argument).
  void step(double dt, Integrator integrator);

  std::size_t vertexCount() const { return rest_.size() / 3; }
  const Eigen::VectorXd& restPositions() const { return rest_; }
  const Eigen::VectorXd& positions() const { return x_; }
  const Eigen::VectorXd& velocities() const { return v_; }
  const Eigen::VectorXd& lumpedMass() const { return mass_; }  // #V, kg
  glm::dvec3 position(std::size_t vertex) const;
  glm::dvec3 displacement(std::size_t vertex) const;  // x - X, m

  // Replace the state (length 3 #V, else std::invalid_argument). Fixed vertices are not forced back to
  // rest; every step() zeroes their velocity and keeps their position.
  void setPositions(const Eigen::VectorXd& x);
  void setVelocities(const Eigen::VectorXd& v);

  Eigen::VectorXd elasticForces() const;  // 3 #V, N, corotated f_int at the current positions
  double kineticEnergy() const;           // J
  double elasticEnergy() const;           // J, sum of corotatedEnergy
  double gravityPotential() const;        // J, -sum m_i g . x_i

  const Counters& counters() const { return counters_; }
  void resetCounters() { counters_ = {}; }

 private:
  void initElements(const Lame& lame);                        // elements_, mass_ (needs rest_)
  void initFreeDofs(const std::vector<std::uint32_t>& fixed);  // freeDof_, freeMass_ (needs mass_)
  std::array<Vec3, 4> gather(const Eigen::VectorXd& x, std::size_t tet) const;
  Eigen::VectorXd externalForces() const;
  // R_e from x_, f_int(x_) (3 #V) into force_, K' on the free DOFs into stiffness_.
  void assembleAtCurrentPositions();
  Eigen::VectorXd freePart(const Eigen::VectorXd& full) const;
  void addFreePart(const Eigen::VectorXd& freeValues, double scale, Eigen::VectorXd& full) const;
  // Solves (massScale M + stiffnessScale K') y = rhs on the free DOFs, warm-started at 0.
  Eigen::VectorXd solve(double massScale, double stiffnessScale, const Eigen::VectorXd& rhs, double tolerance);
  // x_ = xStart + dx and v_ = v on the free DOFs (dx, v: free-DOF vectors); fixed vertices keep x, get v = 0.
  void setFreeState(const Eigen::VectorXd& xStart, const Eigen::VectorXd& dx, const Eigen::VectorXd& v);
  void stepBackwardEuler(double dt);
  void stepNewmark(double dt);

  Material material_;
  SolverOptions options_;
  Vec3 gravity_;
  std::vector<glm::uvec4> tets_;
  std::vector<TetElement> elements_;
  std::vector<Mat3> rotation_;        // #T, from the latest assembly
  Eigen::VectorXd rest_, x_, v_;      // 3 #V
  Eigen::VectorXd acceleration_;      // 3 #V, Newmark's a_n
  bool accelerationValid_ = false;
  Eigen::VectorXd mass_;              // #V
  Eigen::VectorXd freeMass_;          // #free DOFs, the lumped mass per free DOF
  std::vector<std::int32_t> freeDof_;  // #V: first free DOF of the vertex, -1 when fixed
  AssemblyPattern pattern_;
  Eigen::SparseMatrix<double> stiffness_;  // K' on the free DOFs (both triangles stored)
  Eigen::SparseMatrix<double> system_;     // same pattern: massScale M + stiffnessScale K'
  Eigen::VectorXd force_;                  // 3 #V, f_int from the latest assembly
  Counters counters_;
};

}  // namespace mfem::fem
