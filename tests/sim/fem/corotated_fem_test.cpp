// Tests src/sim/fem/corotated_fem.cpp: setup (mass, DOFs, bad input), forces and energies of a whole mesh.
#include "sim/fem/corotated_fem.h"

#include "fem_test_meshes.h"

#include <Eigen/Geometry>
#include <gtest/gtest.h>

#include <stdexcept>

namespace mfem::fem {
namespace {

const glm::dvec3 kNoGravity(0.0);

TEST(CorotatedFem, LumpedMassIsExact) {
  const mesh::TetMesh m = test::makeBoxMesh(4, 2, 3, {0.4, 0.2, 0.3});
  const Material material{.youngModulus = 1e6, .poissonRatio = 0.3, .density = 800.0};
  const CorotatedFem fem(m, material, {}, kNoGravity);
  constexpr double kRelTol = 1e-12;  // sum of 144 tet volumes, round-off only
  EXPECT_NEAR(fem.lumpedMass().sum(), 800.0 * 0.4 * 0.2 * 0.3, kRelTol * 19.2);
  EXPECT_GT(fem.lumpedMass().minCoeff(), 0.0);
}

TEST(CorotatedFem, RigidMotionGivesZeroElasticForce) {
  const mesh::TetMesh m = test::makeBoxMesh(6, 2, 2, {0.6, 0.2, 0.2});
  CorotatedFem fem(m, Material{}, {}, kNoGravity);
  const Mat3 q = Eigen::AngleAxisd(M_PI / 2, Vec3(0.3, -1.0, 0.7).normalized()).toRotationMatrix();
  Eigen::VectorXd x = fem.restPositions();
  for (std::size_t i = 0; i < fem.vertexCount(); ++i) x.segment<3>(3 * i) = q * x.segment<3>(3 * i) + Vec3(1.0, 2.0, -3.0);
  fem.setPositions(x);
  // E = 1e8 Pa: a 1% strain gives element forces ~1e3 N; rigid motion must leave round-off only.
  constexpr double kForceTol = 1e-6;  // N
  EXPECT_LT(fem.elasticForces().lpNorm<Eigen::Infinity>(), kForceTol);
  constexpr double kEnergyTol = 1e-12;  // J; a 1% strain stores ~1e2 J in this box
  EXPECT_LT(fem.elasticEnergy(), kEnergyTol);
}

TEST(CorotatedFem, DeformedMeshForcesHaveNoNetForceOrTorque) {
  const mesh::TetMesh m = test::makeBoxMesh(6, 2, 2, {0.6, 0.2, 0.2});
  CorotatedFem fem(m, Material{}, {}, kNoGravity);
  Eigen::VectorXd x = fem.restPositions();
  for (std::size_t i = 0; i < fem.vertexCount(); ++i) {
    const Vec3 p = x.segment<3>(3 * i);
    // Bend and twist: large rotations (up to ~0.6 rad) plus stretch.
    const Mat3 r = Eigen::AngleAxisd(p.x(), Vec3::UnitX()).toRotationMatrix() *
                   Eigen::AngleAxisd(0.5 * p.x(), Vec3::UnitY()).toRotationMatrix();
    x.segment<3>(3 * i) = r * Vec3(1.05 * p.x(), p.y(), 0.97 * p.z());
  }
  fem.setPositions(x);
  const Eigen::VectorXd f = fem.elasticForces();
  Vec3 sum = Vec3::Zero(), torque = Vec3::Zero();
  for (std::size_t i = 0; i < fem.vertexCount(); ++i) {
    sum += f.segment<3>(3 * i);
    torque += x.segment<3>(3 * i).cross(f.segment<3>(3 * i));
  }
  const double scale = f.lpNorm<Eigen::Infinity>();
  ASSERT_GT(scale, 1e3) << "the deformation must load the mesh";
  constexpr double kRelTol = 1e-11;  // round-off relative to the largest vertex force, lever arms < 1 m
  EXPECT_LT(sum.norm(), kRelTol * scale);
  EXPECT_LT(torque.norm(), kRelTol * scale);
  EXPECT_GT(fem.elasticEnergy(), 0.0);
}

TEST(CorotatedFem, BadInputThrows) {
  const mesh::TetMesh m = test::makeBoxMesh(1, 1, 1, {1.0, 1.0, 1.0});
  EXPECT_THROW(CorotatedFem(m, Material{}, {8}, kNoGravity), std::invalid_argument);  // 8 vertices: 0..7
  EXPECT_THROW(CorotatedFem(m, Material{.density = 0.0}, {}, kNoGravity), std::invalid_argument);
  EXPECT_THROW(CorotatedFem(m, Material{.poissonRatio = 0.5}, {}, kNoGravity), std::invalid_argument);
  mesh::TetMesh flipped = m;
  std::swap(flipped.tets[0].y, flipped.tets[0].z);
  EXPECT_THROW(CorotatedFem(flipped, Material{}, {}, kNoGravity), std::invalid_argument);
  mesh::TetMesh lonely = m;
  lonely.position.push_back({5.0, 5.0, 5.0});
  EXPECT_THROW(CorotatedFem(lonely, Material{}, {}, kNoGravity), std::invalid_argument);
  CorotatedFem fem(m, Material{}, {}, kNoGravity);
  EXPECT_THROW(fem.setPositions(Eigen::VectorXd::Zero(3)), std::invalid_argument);
  EXPECT_THROW(fem.step(0.0, Integrator::Newmark), std::invalid_argument);
}

TEST(CorotatedFem, GravityPotentialMatchesMassTimesHeight) {
  const mesh::TetMesh m = test::makeBoxMesh(2, 2, 2, {1.0, 1.0, 1.0});
  const CorotatedFem fem(m, Material{.density = 1000.0}, {}, {0.0, 0.0, -9.81});
  constexpr double kRelTol = 1e-12;  // centre of mass at z = 0.5 exactly; round-off only
  EXPECT_NEAR(fem.gravityPotential(), 1000.0 * 9.81 * 0.5, kRelTol * 4905.0);
}

}  // namespace
}  // namespace mfem::fem
