// Simulation points of another resolution and the map the rendered mesh follows them by
// (src/mesh/resample.cpp, vertex_map.cpp, tet_locator.cpp).
#include "resample.h"

#include "generate_liver.h"
#include "mesh_stats.h"
#include "remesh.h"
#include "tet_locator.h"
#include "vertex_map.h"

#include <gtest/gtest.h>

#include <cmath>

using namespace mfem;

namespace {

double diagonal(const mesh::TetMesh& m) {
  const mesh::Box b = mesh::boundingBox(m.position);
  return glm::length(b.max - b.min);
}

// An affine motion with a rotation, a stretch and a shift: every map must carry it exactly.
glm::dvec3 affine(const glm::dvec3& p) {
  const double c = std::cos(0.7), s = std::sin(0.7);
  const glm::dmat3 R(c, s, 0, -s, c, 0, 0, 0, 1);
  return R * glm::dmat3(1.3, 0.1, 0, 0, 0.8, 0.2, 0.05, 0, 1.1) * p + glm::dvec3(0.3, -1.0, 2.0);
}

void expectAffineExact(const mesh::VertexMap& map, const mesh::TetMesh& sim, const std::vector<glm::dvec3>& render) {
  std::vector<glm::dvec3> moved(sim.position.size());
  for (std::size_t i = 0; i < moved.size(); ++i) moved[i] = affine(sim.position[i]);
  const std::vector<glm::dvec3> mapped = mesh::mapPositions(map, moved);
  const double tolerance = 1e-9 * glm::length(affine(glm::dvec3(1.0)) - affine(glm::dvec3(0.0)));
  double worst = 0.0;
  for (std::size_t v = 0; v < render.size(); ++v) worst = std::max(worst, glm::length(mapped[v] - affine(render[v])));
  EXPECT_LT(worst, tolerance * 10.0) << "an affine motion is not carried exactly";
}

}  // namespace

TEST(TetLocator, FindsTheTetHoldingAPointAndItsWeights) {
  const mesh::TetMesh liver = mesh::generateLiver();
  const mesh::TetLocator locator(liver);
  for (std::uint32_t t = 0; t < liver.tets.size(); t += 97) {
    glm::dvec3 c(0.0);
    for (int a = 0; a < 4; ++a) c += 0.25 * liver.position[liver.tets[t][a]];
    const mesh::TetLocator::Hit hit = locator.locate(c);
    ASSERT_TRUE(hit.inside);
    EXPECT_EQ(hit.tet, t);  // a centroid lies in its own tet alone
    for (int a = 0; a < 4; ++a) EXPECT_NEAR(hit.barycentric[a], 0.25, 1e-9);
  }
  const mesh::Box b = mesh::boundingBox(liver.position);
  EXPECT_FALSE(locator.locate(b.max + (b.max - b.min)).inside);
}

TEST(ResampleBody, RefinesAboveTheVertexCountKeepingEverySurfaceVertex) {
  const mesh::TetMesh liver = mesh::generateLiver();
  const std::size_t target = 2 * liver.position.size();
  const mesh::TetMesh sim = mesh::resampleBody(liver, target, "liver");
  EXPECT_NEAR(double(sim.position.size()), double(target), 0.1 * double(target));
  const mesh::VertexMap map = mesh::mapVertices(sim, liver.position, 1e-9 * diagonal(liver));
  ASSERT_EQ(map.size(), liver.position.size());
  // The surface vertices (and maybe some interior ones) coincide; the interior ones lie in a tet.
  EXPECT_GT(map.coincident, liver.position.size() / 2);
  EXPECT_EQ(map.outside, 0u);
  EXPECT_EQ(map.coincident + map.inside, liver.position.size());
  expectAffineExact(map, sim, liver.position);
}

TEST(ResampleBody, CoarsensBelowTheVertexCountToASubsetOfTheBodysVertices) {
  const mesh::TetMesh liver = mesh::generateLiver();
  const std::size_t target = liver.position.size() / 3;
  const mesh::TetMesh sim = mesh::resampleBody(liver, target, "liver");
  // About the target (the clustering's acceptance, less the points carving drops).
  EXPECT_NEAR(double(sim.position.size()), double(target), 0.15 * double(target));
  EXPECT_EQ(sim.report.flippedTets + mesh::invertedTets(sim.tets, sim.position), sim.report.flippedTets);
  // Carved to the body: no more volume than the body, and most of it.
  EXPECT_LE(mesh::meshVolume(sim), mesh::meshVolume(liver) * (1.0 + 1e-9));
  EXPECT_GT(mesh::meshVolume(sim), 0.8 * mesh::meshVolume(liver));
  // Every simulation point is a vertex of the body, exactly.
  const std::vector<std::uint32_t> back = mesh::matchVertices(sim.position, liver.position, 1e-12 * diagonal(liver));
  for (std::size_t i = 0; i < back.size(); ++i) EXPECT_NE(back[i], mesh::kNoVertex) << "point " << i;
  const mesh::VertexMap map = mesh::mapVertices(sim, liver.position, 1e-9 * diagonal(liver));
  EXPECT_EQ(map.coincident, sim.position.size());
  EXPECT_EQ(map.coincident + map.inside + map.outside, liver.position.size());
  expectAffineExact(map, sim, liver.position);
  // A coinciding render vertex moves exactly with its point.
  std::vector<double> scalar(sim.position.size());
  for (std::size_t i = 0; i < scalar.size(); ++i) scalar[i] = double(i);
  const std::vector<double> mapped = mesh::mapScalars(map, scalar);
  for (std::size_t i = 0; i < back.size(); ++i) EXPECT_EQ(mapped[back[i]], double(i));
}

TEST(ResampleBody, RejectsTooFewPoints) {
  const mesh::TetMesh liver = mesh::generateLiver();
  try {
    mesh::resampleBody(liver, 3, "liver.tet");
    FAIL() << "3 points accepted";
  } catch (const mesh::MeshError& e) {
    EXPECT_NE(std::string(e.what()).find("liver.tet:0: simulation.points: 3 is fewer than"), std::string::npos) << e.what();
  }
}
