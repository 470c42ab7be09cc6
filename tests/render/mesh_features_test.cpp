// Tests src/render/mesh_features.cpp on hand-built meshes: boundary faces, edges, distance field.
#include "mesh/generate_beam.h"
#include "render/mesh_features.h"

#include <gtest/gtest.h>

using namespace mfem;
using namespace mfem::render;

namespace {
// Two positively oriented tets sharing face (1, 2, 3).
mesh::TetMesh twoTets() {
  mesh::TetMesh m;
  m.position = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {0, 0, 1}, {1, 1, 1}};
  m.tets = {glm::uvec4(0, 1, 2, 3), glm::uvec4(4, 1, 3, 2)};
  return m;
}
}  // namespace

TEST(MeshFeatures, BoundaryFacesExcludeSharedFaceAndPointOutwards) {
  const mesh::TetMesh m = twoTets();
  const std::vector<glm::uvec3> faces = boundaryFaces(m);
  EXPECT_EQ(faces.size(), 6u);
  const glm::dvec3 centre = (m.position[0] + m.position[1] + m.position[2] + m.position[3] + m.position[4]) / 5.0;
  for (const glm::uvec3& f : faces) {
    const glm::dvec3 a = m.position[f.x], b = m.position[f.y], c = m.position[f.z];
    EXPECT_GT(glm::dot(glm::cross(b - a, c - a), (a + b + c) / 3.0 - centre), 0.0);
  }
}

TEST(MeshFeatures, UniqueEdgesCountsSharedEdgesOnce) {
  EXPECT_EQ(uniqueEdges(twoTets()).size(), 9u);  // 6 + 6 - 3 shared
}

TEST(MeshFeatures, DistanceToSurfaceOfInteriorVertex) {
  // A unit cube split around an interior centre vertex: 12 boundary triangles, centre at 0.5.
  mesh::TetMesh m;
  m.position = {{0, 0, 0}, {1, 0, 0}, {1, 1, 0}, {0, 1, 0}, {0, 0, 1}, {1, 0, 1}, {1, 1, 1}, {0, 1, 1}, {0.5, 0.4, 0.5}};
  const unsigned quads[6][4] = {{0, 3, 2, 1}, {4, 5, 6, 7}, {0, 1, 5, 4}, {2, 3, 7, 6}, {1, 2, 6, 5}, {0, 4, 7, 3}};
  for (const auto& q : quads) {
    m.tets.emplace_back(8, q[0], q[1], q[2]);
    m.tets.emplace_back(8, q[0], q[2], q[3]);
  }
  const std::vector<glm::uvec3> faces = boundaryFaces(m);
  ASSERT_EQ(faces.size(), 12u);
  const std::vector<float> d = distanceToSurface(m, faces);
  for (int v = 0; v < 8; ++v) EXPECT_EQ(d[std::size_t(v)], 0.0f);
  EXPECT_FLOAT_EQ(d[8], 1.0f);  // the only interior vertex has the largest distance (0.4)
}

// Cauchy's mean chord 4 V / S: a 0.3 x 0.3 x 1.0 box has V = 0.09, S = 1.38, 4 V / S = 0.26087 m.
TEST(MeshFeatures, MeanChordOfABoxIsFourVolumeOverArea) {
  const mfem::mesh::TetMesh box = mfem::mesh::generateBeam(4, 4, 11, 0.3, 0.3, 1.0);
  EXPECT_NEAR(mfem::render::meanChord(box, mfem::render::boundaryFaces(box)), 4.0 * 0.09 / 1.38, 1e-12);
}
