#pragma once
// Per-tetrahedron kernels of corotated linear FEM (Müller & Gross 2004, "Interactive Virtual
// Materials", Sec. 3-4: stiffness warping with the element rotation from the polar decomposition).
// Pure functions, double precision, no state. Positions in metres, stiffness in N/m.
#include <Eigen/Core>

#include <array>

namespace mfem::fem {

using Vec3 = Eigen::Vector3d;
using Mat3 = Eigen::Matrix3d;

// Lamé parameters from Young's modulus E (Pa) and Poisson's ratio nu (-1 < nu < 0.5).
struct Lame {
  double lambda;  // Pa
  double mu;      // Pa
};
Lame lameFromYoung(double youngModulus, double poissonRatio);

// Rest data of one tet, computed once by initTetElement.
struct TetElement {
  Mat3 restInverse;                // Dm^-1, Dm = [X1-X0, X2-X0, X3-X0] (rest frame)
  double volume = 0.0;             // m^3, > 0 for a positively oriented tet
  std::array<Vec3, 4> gradient;    // rest-frame gradients of the 4 linear shape functions, 1/m
  std::array<Mat3, 16> stiffness;  // K_ab (a, b = 0..3) at index 4a+b, N/m, rest frame; K_ba = K_ab^T
};

// Rest data from the 4 rest positions (rest frame, metres). Linear isotropic elasticity:
// K_ab = V (lambda g_a g_b^T + mu g_b g_a^T + mu (g_a . g_b) I).
// Throws std::invalid_argument when the tet is degenerate or negatively oriented (det Dm <= 0).
TetElement initTetElement(const std::array<Vec3, 4>& rest, const Lame& lame);

// Deformation gradient F = Ds Dm^-1 of the current positions x (deformed frame).
Mat3 deformationGradient(const TetElement& element, const std::array<Vec3, 4>& x);

// Rotation of the polar decomposition F = R S (via SVD, F = U Sigma V^T, R = U V^T). For an
// inverted element (det F < 0) the column of U with the smallest singular value is negated, so R is
// always a proper rotation (det R = +1); a degenerate F still returns a rotation.
Mat3 polarRotation(const Mat3& deformationGradient);

// Corotated elastic forces on the 4 vertices (N, deformed frame):
// f_a = -R sum_b K_ab (R^T x_b - X_b). Zero for any rigid motion; sum to zero; zero net torque
// when R comes from polarRotation (R^T F is then symmetric).
std::array<Vec3, 4> corotatedForces(const TetElement& element, const Mat3& rotation,
                                    const std::array<Vec3, 4>& rest,
                                    const std::array<Vec3, 4>& x);

// Elastic energy 1/2 sum_ab u_a^T K_ab u_b with u_a = R^T x_a - X_a (J); corotatedForces is its
// negative gradient when R comes from polarRotation.
double corotatedEnergy(const TetElement& element, const Mat3& rotation,
                       const std::array<Vec3, 4>& rest, const std::array<Vec3, 4>& x);

}  // namespace mfem::fem
