// The rendered mesh following simulation points of their own (src/app/mapped_simulation.cpp,
// shaders/render/map_vertices.comp): the GPU map against the host's double one, the exact copy
// of coinciding vertices, export and the folded meter on the rendered mesh, picking and dragging
// the rendered vertex the user sees.
#include "app/cpu_simulation.h"
#include "app/gpu_simulation.h"
#include "app/mapped_simulation.h"
#include "app/paths.h"
#include "app/session.h"
#include "gl_fixture.h"
#include "mesh/mesh_stats.h"
#include "sim/core/precompute.h"
#include "sim/gpu/records.h"

#include <cstring>

using namespace mfem;

namespace {

class MappedSimulation : public test::GlTest, public ::testing::WithParamInterface<app::Backend> {};

std::vector<glm::vec4> readVec4(const gl::Buffer& b, std::size_t count) {  // test-only readback
  std::vector<glm::vec4> out(count);
  glGetNamedBufferSubData(b.id(), 0, GLsizeiptr(count * sizeof(glm::vec4)), out.data());
  return out;
}

// Puts the inner backend's points at `x` (test hook of either solver), at rest.
void setInnerState(app::MappedSimulation& mapped, const std::vector<glm::dvec3>& x) {
  const std::vector<glm::dvec3> v(x.size(), glm::dvec3(0.0));
  if (auto* cpu = dynamic_cast<app::CpuSimulation*>(&mapped.inner())) cpu->solver().setState(x, v);
  else dynamic_cast<app::GpuSimulation&>(mapped.inner()).solver().setState(x, v);
}

// The inner solver's tet-term scale (sim::core::PointData::stabilizationScale).
double innerStabilizationScale(app::MappedSimulation& mapped) {
  if (auto* cpu = dynamic_cast<app::CpuSimulation*>(&mapped.inner())) return cpu->solver().pointData().stabilizationScale;
  return dynamic_cast<app::GpuSimulation&>(mapped.inner()).solver().pointData().stabilizationScale;
}

sim::gpu::PickRecord readRecord(const gl::Buffer& b) {  // test-only readback
  sim::gpu::PickRecord r;
  glGetNamedBufferSubData(b.id(), 0, sizeof(r), &r);
  return r;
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
  const std::vector<glm::vec4> inner = readVec4(mapped->inner().positionBuffer(), mapped->pointCount());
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
  // Coarser points than the rendered mesh: the tet term keeps k times the rendered mesh's spacing.
  const double spacing = sim::core::meanTetEdge(session.input.mesh) / sim::core::meanTetEdge(mapped->simulationMesh());
  EXPECT_LT(spacing, 0.95);
  EXPECT_DOUBLE_EQ(innerStabilizationScale(*mapped), spacing);
}

TEST_P(MappedSimulation, RefinedPointsKeepTheTetTermAsItIs) {
  app::Session session = app::openSession(app::dataDir() / "scenes" / "liver.json", GetParam(), {"simulation.points=1500"});
  auto* mapped = dynamic_cast<app::MappedSimulation*>(session.simulation.get());
  ASSERT_NE(mapped, nullptr);
  EXPECT_GT(mapped->pointCount(), session.input.mesh.position.size());
  EXPECT_EQ(innerStabilizationScale(*mapped), 1.0);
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

TEST_P(MappedSimulation, FoldedMeterCountsEveryRenderedTetOfAMirroredBody) {
  // The positive control of the meter: the simulation points mirrored in x (an affine map, which
  // the vertex map reproduces exactly) turn every rendered tet inside out.
  app::Session session = app::openSession(app::dataDir() / "scenes" / "liver.json", GetParam(), {"simulation.points=600"});
  auto& mapped = dynamic_cast<app::MappedSimulation&>(*session.simulation);
  std::vector<glm::dvec3> x = mapped.simulationMesh().position;
  for (glm::dvec3& p : x) p.x = -p.x;
  setInnerState(mapped, x);
  const std::size_t tets = session.input.mesh.tets.size();
  EXPECT_EQ(mesh::invertedTets(session.input.mesh.tets, mapped.readPositions()), tets);
  EXPECT_EQ(mapped.summary().invertedTets, tets);
  if (GetParam() == app::Backend::Gpu) {
    mapped.positionBuffer();  // maps this state and requests its count
    glFinish();
    mapped.scalarBuffer();  // the same state, its scalar mapped: polls the count
  }
  ASSERT_TRUE(mapped.invertedTets().has_value());
  EXPECT_EQ(*mapped.invertedTets(), tets);
}

TEST_P(MappedSimulation, PressGrabsTheRenderedVertexNearestTheRayAndDragsIt) {
  // A coarsened liver: pick a rendered vertex that is no simulation point, straight down a ray
  // through it, then move the ray sideways and hold: that vertex follows it.
  app::Session session = app::openSession(app::dataDir() / "scenes" / "liver.json", GetParam(),
                                          {"simulation.points=600", "gravity=[0,0,0]"});
  auto& mapped = dynamic_cast<app::MappedSimulation&>(*session.simulation);
  const sim::Settings& settings = session.input.scene.settings;
  const std::vector<glm::dvec3>& rest = session.input.mesh.position;
  const mesh::Box b = mesh::boundingBox(rest);
  const double size = glm::length(b.max - b.min);
  std::size_t v = 0;  // the uppermost (largest z) vertex that moves as a blend of points
  for (std::size_t i = 0; i < rest.size(); ++i)
    if (mapped.map().weight[i].x < 1.0 && (mapped.map().weight[v].x == 1.0 || rest[i].z > rest[v].z)) v = i;
  ASSERT_LT(mapped.map().weight[v].x, 1.0);
  const glm::vec3 down(0.0f, 0.0f, -1.0f);
  const glm::dvec3 above = rest[v] + glm::dvec3(0.0, 0.0, size);
  mapped.setPickRay(glm::vec3(above), down, true);
  mapped.step(settings, 0);
  const sim::gpu::PickRecord r = readRecord(mapped.pickRecord());
  ASSERT_EQ(r.found, 1u);
  EXPECT_EQ(r.shown, v) << "the rendered vertex on the ray";
  EXPECT_EQ(r.index, mesh::carrier(mapped.map(), v)) << "the simulation point carrying it is dragged";
  EXPECT_NEAR(r.depth, size, 1e-5 * size);
  const glm::dvec3 shift(0.05 * size, 0.0, 0.0);
  for (int f = 0; f < 60; ++f) {
    mapped.setPickRay(glm::vec3(above + shift), down, true);
    mapped.step(settings, 0);
  }
  const glm::dvec3 moved = mapped.readPositions()[v] - rest[v];
  EXPECT_GT(moved.x, 0.5 * shift.x) << "the grabbed vertex did not follow the ray";
  EXPECT_LT(moved.x, 1.5 * shift.x);
  EXPECT_LT(std::abs(moved.y), 0.5 * shift.x) << "pulled off the ray";
  mapped.setPickRay(glm::vec3(above + shift), down, false);
  for (int f = 0; f < 60; ++f) mapped.step(settings, 0);
  EXPECT_LT(std::abs(mapped.readPositions()[v].x - rest[v].x), 0.5 * moved.x) << "released: springs back";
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
