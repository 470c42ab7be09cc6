#include "app/export_state.h"
#include "app/point_fields.h"
#include "app/vtu_writer.h"
#include "mesh/load_mesh.h"
#include "sim/cpu/cpu_solver.h"

#include <gtest/gtest.h>

#include <filesystem>

using namespace mfem;

namespace {
// A 3x3x3 lattice of unit cubes split into 5 tets each (the layout of the project's beam), m.
mesh::TetMesh lattice(int n = 3) {
  mesh::TetMesh m;
  auto id = [n](int i, int j, int k) { return unsigned((k * (n + 1) + j) * (n + 1) + i); };
  for (int k = 0; k <= n; ++k)
    for (int j = 0; j <= n; ++j)
      for (int i = 0; i <= n; ++i) m.position.emplace_back(i * 0.1, j * 0.1, k * 0.1);
  for (int k = 0; k < n; ++k)
    for (int j = 0; j < n; ++j)
      for (int i = 0; i < n; ++i) {
        const unsigned c[8] = {id(i, j, k), id(i + 1, j, k), id(i, j + 1, k), id(i + 1, j + 1, k),
                               id(i, j, k + 1), id(i + 1, j, k + 1), id(i, j + 1, k + 1), id(i + 1, j + 1, k + 1)};
        const bool odd = (i + j + k) % 2;
        const int t[5][4] = {{0, 1, 2, 4}, {1, 3, 2, 7}, {1, 4, 5, 7}, {2, 7, 6, 4}, {1, 2, 4, 7}};
        const int u[5][4] = {{0, 1, 3, 5}, {0, 3, 2, 6}, {0, 5, 4, 6}, {3, 6, 7, 5}, {0, 3, 5, 6}};
        for (const auto& tet : odd ? u : t) {
          glm::uvec4 v(c[tet[0]], c[tet[1]], c[tet[2]], c[tet[3]]);
          const glm::dvec3 a = m.position[v.x], b = m.position[v.y], cc = m.position[v.z], d = m.position[v.w];
          if (glm::dot(glm::cross(b - a, cc - a), d - a) < 0) std::swap(v.z, v.w);
          m.tets.push_back(v);
        }
      }
  return m;
}

std::vector<glm::dvec3> transformed(const mesh::TetMesh& m, const glm::dmat3& B) {
  std::vector<glm::dvec3> x;
  for (const auto& p : m.position) x.push_back(B * p + glm::dvec3(0.3, -0.2, 0.1));
  return x;
}

// The fields the CPU solver computes at state x (setState runs its strain pass), as export takes them.
app::PointFields solverFields(const mesh::TetMesh& m, const std::vector<glm::dvec3>& x, sim::Settings s = {}) {
  sim::cpu::CpuSolver solver(m, s);
  solver.setState(x, std::vector<glm::dvec3>(x.size(), glm::dvec3(0.0)));
  using sim::PointScalar;
  return app::pointFields(m.position, x, solver.scalar(PointScalar::StrainEnergy), solver.scalar(PointScalar::VonMises),
                          solver.scalar(PointScalar::DetF));
}
}  // namespace

TEST(PointFields, RigidMotionHasNoStrainEnergyNoStressAndUnitDetF) {
  constexpr double kTolerance = 1e-9;  // double precision, exact MLS gradient for affine motion
  const mesh::TetMesh m = lattice();
  const double c = std::cos(0.7), s = std::sin(0.7);
  const glm::dmat3 R(c, s, 0, -s, c, 0, 0, 0, 1);
  const app::PointFields f = solverFields(m, transformed(m, R));
  for (std::size_t i = 0; i < m.position.size(); ++i) {
    EXPECT_NEAR(f.detF[i], 1.0, kTolerance);
    EXPECT_NEAR(f.strainEnergy[i], 0.0, kTolerance * 2e4);  // energy scales with E = 2e4 Pa
    EXPECT_NEAR(f.vonMises[i], 0.0, kTolerance * 2e4);
  }
}

TEST(PointFields, UniformStretchGivesItsDeterminantAndPositiveEnergy) {
  constexpr double kTolerance = 1e-9;  // affine motion is reproduced exactly
  const mesh::TetMesh m = lattice();
  const glm::dmat3 B(1.1, 0, 0, 0, 0.95, 0, 0, 0, 1.02);
  const app::PointFields f = solverFields(m, transformed(m, B));
  for (std::size_t i = 0; i < m.position.size(); ++i) {
    EXPECT_NEAR(f.detF[i], 1.1 * 0.95 * 1.02, kTolerance);
    EXPECT_GT(f.strainEnergy[i], 0.0);
    EXPECT_GT(f.vonMises[i], 0.0);
  }
  EXPECT_THROW(app::pointFields(m.position, {}, f.strainEnergy, f.vonMises, f.detF), std::invalid_argument);
}

TEST(VtuWriter, RoundTripsThroughTheMeshReader) {
  constexpr double kTolerance = 1e-12;  // 17 significant digits written
  const mesh::TetMesh m = lattice();
  const auto x = transformed(m, glm::dmat3(1.05, 0, 0, 0, 0.98, 0, 0.02, 0, 1.0));  // stretch + shear
  const auto file = std::filesystem::temp_directory_path() / "mfem_app_vtu_writer_test.vtu";
  const app::PointFields f = solverFields(m, x);
  app::exportState(file, m, x, f);
  const mesh::TetMesh back = mesh::loadMesh(file);
  ASSERT_EQ(back.position.size(), m.position.size());
  ASSERT_EQ(back.tets.size(), m.tets.size());
  for (std::size_t i = 0; i < x.size(); ++i) EXPECT_LT(glm::length(back.position[i] - x[i]), kTolerance);
  for (std::size_t t = 0; t < m.tets.size(); ++t) EXPECT_EQ(back.tets[t], m.tets[t]);
  // PointData's Scalars attribute names von Mises, the array the reader takes as the scalar.
  ASSERT_EQ(back.scalar.size(), x.size());
  constexpr double kRelative = 1e-12;  // 17 significant digits written and read
  for (std::size_t i = 0; i < x.size(); ++i) {
    EXPECT_GT(f.vonMises[i], 0.0);
    EXPECT_NEAR(back.scalar[i], f.vonMises[i], kRelative * f.vonMises[i]);
  }
  std::filesystem::remove(file);
}

TEST(ExportState, TetRoundTripsAndOtherExtensionsAreRejected) {
  constexpr double kTolerance = 1e-12;  // writeTet writes shortest exact doubles
  const mesh::TetMesh m = lattice(2);
  const auto x = transformed(m, glm::dmat3(0.9));
  const auto dir = std::filesystem::temp_directory_path();
  app::exportState(dir / "mfem_app_export_test.tet", m, x, solverFields(m, x));
  const mesh::TetMesh back = mesh::loadMesh(dir / "mfem_app_export_test.tet");
  ASSERT_EQ(back.position.size(), x.size());
  for (std::size_t i = 0; i < x.size(); ++i) EXPECT_LT(glm::length(back.position[i] - x[i]), kTolerance);
  EXPECT_THROW(app::exportState(dir / "a.obj", m, x, solverFields(m, x)), std::runtime_error);
  EXPECT_THROW(app::exportState(dir / "a.tet", m, {}, solverFields(m, x)), std::runtime_error);
  EXPECT_THROW(app::exportState(dir / "a.vtu", m, x, app::PointFields{}), std::runtime_error);
  std::filesystem::remove(dir / "mfem_app_export_test.tet");
}

TEST(PointFields, ExportedEnergyIsTheSolversIncludingTheStabilisation) {
  constexpr double kRelative = 1e-12;  // the same double sums in another order
  const mesh::TetMesh m = lattice();
  // A saw-tooth on top of a stretch: the MLS gradient misses part of it, the tet term does not.
  std::vector<glm::dvec3> x = transformed(m, glm::dmat3(1.05, 0, 0, 0, 0.98, 0, 0.02, 0, 1.0));
  for (std::size_t i = 0; i < x.size(); ++i) x[i].z += (i % 2 ? 0.004 : -0.004);
  sim::Settings s;
  ASSERT_GT(s.material.stabilization, 0.0);
  sim::cpu::CpuSolver solver(m, s);
  solver.setState(x, std::vector<glm::dvec3>(x.size(), glm::dvec3(0.0)));
  const app::PointFields f = solverFields(m, x, s);
  double exported = 0.0;
  for (std::size_t i = 0; i < x.size(); ++i) exported += solver.pointData().volume[i] * f.strainEnergy[i];
  EXPECT_NEAR(exported, solver.elasticEnergy(), kRelative * solver.elasticEnergy());
  sim::Settings plain = s;  // the control: without the tet term the energy is lower
  plain.material.stabilization = 0.0;
  const app::PointFields g = solverFields(m, x, plain);
  double unstabilised = 0.0;
  for (std::size_t i = 0; i < x.size(); ++i) unstabilised += solver.pointData().volume[i] * g.strainEnergy[i];
  EXPECT_LT(unstabilised, exported * 0.99);
}
