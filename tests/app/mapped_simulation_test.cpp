// The rendered mesh following simulation points of their own (src/app/mapped_simulation.cpp,
// shaders/render/map_vertices.comp): the GPU map against the host's double one, the exact copy
// of coinciding vertices, export and the folded meter on the rendered mesh.
#include "app/mapped_simulation.h"
#include "app/paths.h"
#include "app/session.h"
#include "gl_fixture.h"
#include "mesh/mesh_stats.h"

#include <cstring>

using namespace mfem;

namespace {

class MappedSimulation : public test::GlTest, public ::testing::WithParamInterface<app::Backend> {};

std::vector<glm::vec4> readVec4(const gl::Buffer& b, std::size_t count) {  // test-only readback
  std::vector<glm::vec4> out(count);
  glGetNamedBufferSubData(b.id(), 0, GLsizeiptr(count * sizeof(glm::vec4)), out.data());
  return out;
}

}  // namespace

TEST_P(MappedSimulation, GpuMapMatchesTheHostMapAndCopiesCoincidingVertices) {
  // The liver scene sagging on about half its points (a coarsened subset of its vertices).
  app::Session session = app::openSession(app::dataDir() / "scenes" / "liver.json", GetParam(), {"simulation.points=600"});
  auto* mapped = dynamic_cast<app::MappedSimulation*>(session.simulation.get());
  ASSERT_NE(mapped, nullptr);
  const std::size_t nv = session.input.mesh.position.size();
  EXPECT_EQ(mapped->renderVertexCount(), nv);
  EXPECT_NEAR(double(mapped->pointCount()), 600.0, 90.0);
  for (int f = 0; f < 20; ++f) mapped->step(session.input.scene.settings, 0);
  const std::vector<glm::vec4> gpu = readVec4(mapped->positionBuffer(), nv);
  const std::vector<glm::dvec3> host = mapped->readPositions();  // the inner state, mapped in double
  const std::vector<glm::vec4> inner = readVec4(mapped->markerPositionBuffer(), mapped->pointCount());
  const mesh::Box b = mesh::boundingBox(session.input.mesh.position);
  const double size = glm::length(b.max - b.min);
  double worst = 0.0, moved = 0.0;
  std::size_t exact = 0;
  for (std::size_t v = 0; v < nv; ++v) {
    worst = std::max(worst, glm::length(glm::dvec3(gpu[v]) - host[v]));
    moved = std::max(moved, glm::length(host[v] - session.input.mesh.position[v]));
    const glm::dvec4 w = mapped->map().weight[v];
    if (w.x == 1.0 && w.y == 0.0 && w.z == 0.0 && w.w == 0.0) {
      EXPECT_EQ(std::memcmp(&gpu[v], &inner[mapped->map().point[v].x], 3 * sizeof(float)), 0) << "vertex " << v;
      ++exact;
    }
  }
  EXPECT_GT(moved, 1e-3 * size) << "nothing sagged: the comparison would be empty";
  // float32 positions and weights against double: a few float ulps of the body's size.
  EXPECT_LT(worst, 1e-6 * size);
  EXPECT_EQ(exact, mapped->map().coincident);
  EXPECT_EQ(mapped->map().coincident, mapped->pointCount());  // a coarsened body's points are all render vertices
}

TEST_P(MappedSimulation, ExportSummaryAndMeterDescribeTheRenderedMesh) {
  app::Session session = app::openSession(app::dataDir() / "scenes" / "liver.json", GetParam(), {"simulation.points=2000"});
  app::Simulation& sim = *session.simulation;
  const std::size_t nv = session.input.mesh.position.size();
  ASSERT_GT(sim.pointCount(), nv);
  for (int f = 0; f < 10; ++f) sim.step(session.input.scene.settings, 0);
  const std::vector<glm::dvec3> x = sim.readPositions();
  ASSERT_EQ(x.size(), nv);
  const app::PointFields fields = sim.readPointFields(x);
  app::checkPointFields(fields, nv);  // throws on a size mismatch
  double energy = 0.0;
  for (double e : fields.strainEnergy) energy = std::max(energy, e);
  EXPECT_GT(energy, 0.0);
  const app::Summary s = sim.summary();
  EXPECT_EQ(s.invertedTets, mesh::invertedTets(session.input.mesh.tets, x));
  double maxU = 0.0;
  for (std::size_t v = 0; v < nv; ++v) maxU = std::max(maxU, glm::length(x[v] - session.input.mesh.position[v]));
  EXPECT_DOUBLE_EQ(s.maxDisplacement, maxU);
  if (GetParam() == app::Backend::Cpu) {
    EXPECT_EQ(sim.invertedTets(), s.invertedTets);  // counted on the host every frame
  } else {  // counted on the GPU after each mapping, arriving a frame later
    EXPECT_FALSE(sim.invertedTets().has_value()) << "a count before any mapping";
    sim.positionBuffer();  // maps the state x was read from and requests its count
    glFinish();
    sim.step(session.input.scene.settings, 0);
    sim.positionBuffer();  // polls the arrived count
    ASSERT_TRUE(sim.invertedTets().has_value());
    EXPECT_EQ(*sim.invertedTets(), s.invertedTets);
  }
}

TEST_P(MappedSimulation, TooFewPointsIsAClearErrorNamingTheScene) {
  try {
    app::openSession(app::dataDir() / "scenes" / "liver.json", GetParam(), {"simulation.points=3"});
    FAIL() << "3 simulation points accepted";
  } catch (const std::exception& e) {
    EXPECT_NE(std::string(e.what()).find("liver.json:0: simulation.points: 3 is fewer than"), std::string::npos) << e.what();
  }
}

INSTANTIATE_TEST_SUITE_P(Backends, MappedSimulation, ::testing::Values(app::Backend::Gpu, app::Backend::Cpu),
                         [](const auto& info) { return std::string(app::toString(info.param)); });
