#include "sim/fem/corotated_fem.h"

#include <Eigen/IterativeLinearSolvers>

#include <chrono>
#include <stdexcept>
#include <string>

namespace mfem::fem {

namespace {
double msSince(std::chrono::steady_clock::time_point start) {
  return std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
}

void checkMaterial(const Material& m) {
  if (!(m.density > 0.0)) throw std::invalid_argument("material: density must be > 0");
  if (!(m.rayleighMass >= 0.0) || !(m.rayleighStiffness >= 0.0)) {
    throw std::invalid_argument("material: Rayleigh damping coefficients must be >= 0");
  }
}

template <class Solver>
Eigen::VectorXd runCg(Solver& cg, const Eigen::SparseMatrix<double>& a, const Eigen::VectorXd& rhs, double tolerance,
                      int maxIterations, Counters& counters) {
  cg.setTolerance(tolerance);
  cg.setMaxIterations(maxIterations);
  cg.compute(a);
  Eigen::VectorXd y = cg.solveWithGuess(rhs, Eigen::VectorXd::Zero(rhs.size()));
  counters.lastCgIterations = static_cast<int>(cg.iterations());
  counters.lastCgError = cg.error();
  counters.cgIterations += cg.iterations();
  return y;
}
}  // namespace

CorotatedFem::CorotatedFem(const mesh::TetMesh& mesh, const Material& material,
                           const std::vector<std::uint32_t>& fixed, const glm::dvec3& gravity,
                           const SolverOptions& options)
    : material_(material), options_(options), gravity_(gravity.x, gravity.y, gravity.z), tets_(mesh.tets) {
  checkMaterial(material);
  const std::size_t nv = mesh.position.size();
  rest_.resize(3 * nv);
  for (std::size_t i = 0; i < nv; ++i) rest_.segment<3>(3 * i) = Vec3(mesh.position[i].x, mesh.position[i].y, mesh.position[i].z);
  initElements(lameFromYoung(material.youngModulus, material.poissonRatio));
  initFreeDofs(fixed);
  pattern_ = buildAssemblyPattern(tets_, freeDof_, freeMass_.size(), stiffness_);
  system_ = stiffness_;
  rotation_.assign(tets_.size(), Mat3::Identity());
  x_ = rest_;
  v_ = Eigen::VectorXd::Zero(3 * nv);
  acceleration_ = Eigen::VectorXd::Zero(3 * nv);
  force_ = Eigen::VectorXd::Zero(3 * nv);
}

void CorotatedFem::initElements(const Lame& lame) {
  const std::size_t nv = vertexCount();
  mass_ = Eigen::VectorXd::Zero(nv);
  elements_.reserve(tets_.size());
  for (std::size_t t = 0; t < tets_.size(); ++t) {
    for (int k = 0; k < 4; ++k) {
      if (tets_[t][k] >= nv) throw std::invalid_argument("tet " + std::to_string(t) + ": vertex index out of range");
    }
    try {
      elements_.push_back(initTetElement(gather(rest_, t), lame));
    } catch (const std::invalid_argument& e) {
      throw std::invalid_argument("tet " + std::to_string(t) + ": " + e.what());
    }
    for (int k = 0; k < 4; ++k) mass_[tets_[t][k]] += material_.density * elements_.back().volume / 4.0;
  }
}

void CorotatedFem::initFreeDofs(const std::vector<std::uint32_t>& fixed) {
  const std::size_t nv = vertexCount();
  freeDof_.assign(nv, 0);
  for (std::uint32_t f : fixed) {
    if (f >= nv) throw std::invalid_argument("fixed vertex " + std::to_string(f) + " >= vertex count " + std::to_string(nv));
    freeDof_[f] = -1;
  }
  std::int32_t next = 0;
  for (std::size_t i = 0; i < nv; ++i) {
    if (!(mass_[i] > 0.0)) throw std::invalid_argument("vertex " + std::to_string(i) + " belongs to no tet (zero mass)");
    if (freeDof_[i] >= 0) {
      freeDof_[i] = next;
      next += 3;
    }
  }
  freeMass_.resize(next);
  for (std::size_t i = 0; i < nv; ++i) {
    if (freeDof_[i] >= 0) freeMass_.segment<3>(freeDof_[i]).setConstant(mass_[i]);
  }
}

std::array<Vec3, 4> CorotatedFem::gather(const Eigen::VectorXd& x, std::size_t tet) const {
  std::array<Vec3, 4> p;
  for (int k = 0; k < 4; ++k) p[k] = x.segment<3>(3 * tets_[tet][k]);
  return p;
}

glm::dvec3 CorotatedFem::position(std::size_t vertex) const {
  const Vec3 p = x_.segment<3>(3 * vertex);
  return {p.x(), p.y(), p.z()};
}

glm::dvec3 CorotatedFem::displacement(std::size_t vertex) const {
  const Vec3 u = x_.segment<3>(3 * vertex) - rest_.segment<3>(3 * vertex);
  return {u.x(), u.y(), u.z()};
}

void CorotatedFem::setPositions(const Eigen::VectorXd& x) {
  if (x.size() != rest_.size()) throw std::invalid_argument("setPositions: need 3 #V values");
  x_ = x;
  accelerationValid_ = false;
}

void CorotatedFem::setVelocities(const Eigen::VectorXd& v) {
  if (v.size() != rest_.size()) throw std::invalid_argument("setVelocities: need 3 #V values");
  v_ = v;
  accelerationValid_ = false;
}

Eigen::VectorXd CorotatedFem::elasticForces() const {
  Eigen::VectorXd f = Eigen::VectorXd::Zero(x_.size());
  for (std::size_t t = 0; t < tets_.size(); ++t) {
    const std::array<Vec3, 4> x = gather(x_, t);
    const Mat3 r = polarRotation(deformationGradient(elements_[t], x));
    const std::array<Vec3, 4> ft = corotatedForces(elements_[t], r, gather(rest_, t), x);
    for (int k = 0; k < 4; ++k) f.segment<3>(3 * tets_[t][k]) += ft[k];
  }
  return f;
}

double CorotatedFem::kineticEnergy() const {
  double e = 0.0;
  for (Eigen::Index i = 0; i < mass_.size(); ++i) e += 0.5 * mass_[i] * v_.segment<3>(3 * i).squaredNorm();
  return e;
}

double CorotatedFem::elasticEnergy() const {
  double e = 0.0;
  for (std::size_t t = 0; t < tets_.size(); ++t) {
    const std::array<Vec3, 4> x = gather(x_, t);
    e += corotatedEnergy(elements_[t], polarRotation(deformationGradient(elements_[t], x)), gather(rest_, t), x);
  }
  return e;
}

double CorotatedFem::gravityPotential() const {
  double e = 0.0;
  for (Eigen::Index i = 0; i < mass_.size(); ++i) e -= mass_[i] * gravity_.dot(x_.segment<3>(3 * i));
  return e;
}

Eigen::VectorXd CorotatedFem::externalForces() const {
  Eigen::VectorXd f(x_.size());
  for (Eigen::Index i = 0; i < mass_.size(); ++i) f.segment<3>(3 * i) = mass_[i] * gravity_;
  return f;
}

void CorotatedFem::assembleAtCurrentPositions() {
  const auto start = std::chrono::steady_clock::now();
  force_.setZero();
  std::fill(stiffness_.valuePtr(), stiffness_.valuePtr() + stiffness_.nonZeros(), 0.0);
  double* values = stiffness_.valuePtr();
  for (std::size_t t = 0; t < tets_.size(); ++t) {
    const TetElement& el = elements_[t];
    const std::array<Vec3, 4> x = gather(x_, t);
    const Mat3 r = polarRotation(deformationGradient(el, x));
    rotation_[t] = r;
    const std::array<Vec3, 4> ft = corotatedForces(el, r, gather(rest_, t), x);
    for (int a = 0; a < 4; ++a) {
      force_.segment<3>(3 * tets_[t][a]) += ft[a];
      for (int b = 0; b < 4; ++b) addBlock(pattern_, t, a, b, r * el.stiffness[4 * a + b] * r.transpose(), values);
    }
  }
  counters_.assemblyMs += msSince(start);
}

Eigen::VectorXd CorotatedFem::freePart(const Eigen::VectorXd& full) const {
  Eigen::VectorXd f(freeMass_.size());
  for (std::size_t i = 0; i < freeDof_.size(); ++i) {
    if (freeDof_[i] >= 0) f.segment<3>(freeDof_[i]) = full.segment<3>(3 * i);
  }
  return f;
}

void CorotatedFem::addFreePart(const Eigen::VectorXd& freeValues, double scale, Eigen::VectorXd& full) const {
  for (std::size_t i = 0; i < freeDof_.size(); ++i) {
    if (freeDof_[i] >= 0) full.segment<3>(3 * i) += scale * freeValues.segment<3>(freeDof_[i]);
  }
}

Eigen::VectorXd CorotatedFem::solve(double massScale, double stiffnessScale, const Eigen::VectorXd& rhs,
                                    double tolerance) {
  const auto start = std::chrono::steady_clock::now();
  const Eigen::Index nnz = stiffness_.nonZeros();
  for (Eigen::Index k = 0; k < nnz; ++k) system_.valuePtr()[k] = stiffnessScale * stiffness_.valuePtr()[k];
  for (Eigen::Index i = 0; i < freeMass_.size(); ++i) system_.valuePtr()[pattern_.diagonal[i]] += massScale * freeMass_[i];
  Eigen::VectorXd y;
  if (options_.preconditioner == Preconditioner::Jacobi) {
    Eigen::ConjugateGradient<Eigen::SparseMatrix<double>, Eigen::Lower | Eigen::Upper> cg;
    y = runCg(cg, system_, rhs, tolerance, options_.cgMaxIterations, counters_);
  } else {
    Eigen::ConjugateGradient<Eigen::SparseMatrix<double>, Eigen::Lower, Eigen::IncompleteCholesky<double>> cg;
    y = runCg(cg, system_, rhs, tolerance, options_.cgMaxIterations, counters_);
  }
  counters_.solveMs += msSince(start);
  return y;
}

}  // namespace mfem::fem
