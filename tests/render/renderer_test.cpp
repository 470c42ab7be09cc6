// Tests src/render/renderer.cpp on single tetrahedra with a constant scalar: every pixel's alpha
// must be 1 - exp(-tau l) for the exact chord l of the pixel-centre ray (CPU ray-tet intersection),
// for class-1, class-2 and degenerate projections, orthographic and perspective.
#include "gl_fixture.h"
#include "reference_ray_caster.h"
#include "render/mesh_features.h"
#include "render/offscreen.h"
#include "render/renderer.h"

#include <cmath>
#include <cstdio>

using namespace mfem;
using namespace mfem::render;

namespace {

constexpr int kSize = 128;
constexpr float kTau = 1.5f;  // extinction per unit length: chords of ~1-2 units give alpha 0.8-0.95
const glm::vec3 kColour(0.8f, 0.6f, 0.4f);

mesh::TetMesh singleTet(std::array<glm::dvec3, 4> p) {
  mesh::TetMesh m;
  m.position.assign(p.begin(), p.end());
  m.tets = {glm::uvec4(0, 1, 2, 3)};
  return m;
}

struct Outcome {
  double maxError = 0, colourError = 0;
  int covered = 0;
  GLuint64 triangles = 0;  // emitted by the geometry stage: 3 for class 1, 4 for class 2
};

Outcome renderAndCompare(const mesh::TetMesh& tet, const Camera& camera) {
  OffscreenTarget target(kSize, kSize, GL_RGBA32F);
  Renderer renderer(tet);
  const std::vector<glm::vec4> rest = restPositions4(tet);
  const gl::Buffer positions(GLsizeiptr(rest.size() * sizeof(glm::vec4)), rest.data(), 0);
  RenderSettings settings;
  settings.transfer = TransferFunction::fromControlPoints({{0.0f, glm::vec4(kColour, 1.0f)}});
  settings.opacityScale = kTau;
  target.bind();
  gl::Query primitives(GL_PRIMITIVES_GENERATED);
  glBeginQuery(GL_PRIMITIVES_GENERATED, primitives.id());
  renderer.draw(camera, positions, settings);
  glEndQuery(GL_PRIMITIVES_GENERATED);
  const std::vector<glm::vec4> image = target.readFloat();
  Outcome out;
  glGetQueryObjectui64v(primitives.id(), GL_QUERY_RESULT, &out.triangles);  // test-only wait
  std::array<glm::dvec3, 4> p{tet.position[0], tet.position[1], tet.position[2], tet.position[3]};
  for (int y = 0; y < kSize; ++y)
    for (int x = 0; x < kSize; ++x) {
      const auto chord = test::intersectTet(test::pixelRay(camera, x, y), p, {0, 0, 0, 0});
      const double length = chord ? chord->exit - chord->enter : 0.0;
      const double expected = 1.0 - std::exp(-kTau * length);
      const glm::vec4 got = image[std::size_t(y * kSize + x)];
      out.maxError = std::max(out.maxError, std::abs(double(got.a) - expected));
      out.colourError = std::max(out.colourError, std::abs(double(got.r) - kColour.r * expected));
      if (expected > 0.05) ++out.covered;
    }
  return out;
}

// Per-pixel alpha error: float eye-space arithmetic in the geometry and fragment stages, plus
// pixels whose centre lies within float round-off of a silhouette edge (chord ~ 0 there).
constexpr double kAlphaTolerance = 5e-4;  // measured worst 6e-5 (class 2, perspective)
constexpr int kMinCoverage = 300;  // the tets are sized to cover thousands of the 128^2 pixels

void expectExact(const mesh::TetMesh& tet, const Camera& camera, const char* what, GLuint64 triangles) {
  const Outcome r = renderAndCompare(tet, camera);
  EXPECT_EQ(r.triangles, triangles) << what << ": wrong projection class";
  EXPECT_LT(r.maxError, kAlphaTolerance) << what;
  EXPECT_LT(r.colourError, kAlphaTolerance) << what << ": premultiplied colour = colour x alpha";
  EXPECT_GT(r.covered, kMinCoverage) << what;
  ::testing::Test::RecordProperty(std::string(what) + "_max_alpha_error", std::to_string(r.maxError));
  std::printf("%-22s max alpha error %.2e, max colour error %.2e, %d pixels covered\n", what, r.maxError,
              r.colourError, r.covered);
}

Camera ortho(const glm::vec3& eye, const glm::vec3& target) {
  return lookAt(eye, target, {0, 1, 0}, {kSize, kSize}, {false}, 0.5f, 20.0f, 1.6f);
}
Camera perspective(const glm::vec3& eye, const glm::vec3& target) {
  return lookAt(eye, target, {0, 1, 0}, {kSize, kSize}, {true, 0.8f}, 0.5f, 20.0f);
}

// Apex above the base's interior: class 1 seen from +z.
const mesh::TetMesh kClassOne = singleTet({{{-1, -1, 0}, {1, -1, 0}, {0, 1, 0}, {0.1, -0.2, 1.2}}});
// Two edges crossing when seen from +z: class 2.
const mesh::TetMesh kClassTwo = singleTet({{{-1, 0, 0}, {1, 0, 0}, {0, -1, 1}, {0, 1, 1}}});
// Edge 0-3 parallel to z: seen from +z, vertices 0 and 3 coincide.
const mesh::TetMesh kEdgeOn = singleTet({{{-1, -1, 0}, {1, -1, 0}, {0, 1, 0}, {-1, -1, 1.5}}});
// Face 0-1-2 in the plane y = 0: seen along z it projects to a line.
const mesh::TetMesh kFaceOn = singleTet({{{-1, 0, 0}, {1, 0, 0}, {0.2, 0, 1.2}, {0, 1.2, 0.5}}});

class SingleTet : public test::GlTest {};

}  // namespace

TEST_F(SingleTet, ClassOneOrthographic) { expectExact(kClassOne, ortho({0, 0, 5}, {0, 0, 0}), "class1_ortho", 3); }
TEST_F(SingleTet, ClassOnePerspective) {
  expectExact(kClassOne, perspective({0.4f, 0.3f, 4}, {0, 0, 0.3f}), "class1_persp", 3);
}
TEST_F(SingleTet, ClassTwoOrthographic) { expectExact(kClassTwo, ortho({0, 0, 5}, {0, 0, 0}), "class2_ortho", 4); }
TEST_F(SingleTet, ClassTwoPerspective) {
  expectExact(kClassTwo, perspective({0.2f, -0.3f, 4}, {0, 0, 0.5f}), "class2_persp", 4);
}
TEST_F(SingleTet, ObliqueViewsOfBothTets) {
  expectExact(kClassOne, ortho({3, 2, 2}, {0, 0, 0.3f}), "class1_oblique_ortho", 3);
  expectExact(kClassTwo, perspective({-2, 3, 2.5f}, {0, 0, 0.5f}), "class2_oblique_persp", 4);
}
TEST_F(SingleTet, EdgeOnOrthographic) { expectExact(kEdgeOn, ortho({0, 0, 5}, {0, 0, 0}), "edge_on_ortho", 3); }
TEST_F(SingleTet, EdgeOnPerspective) {
  // The eye on the line of edge 0-3: its two vertices project to the same point.
  expectExact(kEdgeOn, perspective({-1, -1, 5}, {0, 0, 0.5f}), "edge_on_persp", 3);
}
TEST_F(SingleTet, FaceEdgeOnOrthographic) { expectExact(kFaceOn, ortho({0, 0, 5}, {0, 0, 0.5f}), "face_on_ortho", 3); }
TEST_F(SingleTet, FaceEdgeOnPerspective) {
  // The eye in the plane y = 0 of face 0-1-2.
  expectExact(kFaceOn, perspective({0.3f, 0, 5}, {0, 0, 0.5f}), "face_on_persp", 3);
}

// Varying scalar and strong extinction: colour depends on psi, so this checks the HAPT table, its
// orientation (front along x) and the perspective-correct front/back scalars against the exact
// per-segment integral of the reference.
TEST_F(SingleTet, VaryingScalarMatchesSegmentIntegral) {
  mesh::TetMesh tet = kClassTwo;
  tet.scalar = {0.0, 1.0, 0.2, 0.8};
  RenderSettings settings;
  settings.transfer = TransferFunction::fromControlPoints({{0.0f, {1, 0, 0, 1}}, {1.0f, {0, 0.2f, 1, 0.1f}}});
  settings.opacityScale = 4.0f;
  for (const Camera& camera : {perspective({0.2f, -0.3f, 4}, {0, 0, 0.5f}), ortho({0.5f, 3, 2}, {0, 0, 0.5f})}) {
    OffscreenTarget target(kSize, kSize, GL_RGBA32F);
    Renderer renderer(tet);
    const std::vector<glm::vec4> rest = restPositions4(tet);
    const gl::Buffer positions(GLsizeiptr(rest.size() * sizeof(glm::vec4)), rest.data(), 0);
    target.bind();
    renderer.draw(camera, positions, settings);
    const std::vector<glm::vec4> image = target.readFloat();
    const test::ReferenceScene ref{tet.position, tet.tets, tet.scalar, settings.transfer, settings.opacityScale};
    const std::vector<glm::dvec4> expected = test::referenceImage(ref, camera);
    double worst = 0;
    for (std::size_t i = 0; i < image.size(); ++i)
      for (int c = 0; c < 4; ++c) worst = std::max(worst, std::abs(double(image[i][c]) - expected[i][c]));
    // The HAPT table's interpolation of the mean colour (and the psi table it was built from):
    // measured 5.0e-5 orthographic, 2.2e-5 perspective (the three-lookup shader before it: 2.2e-5).
    constexpr double kTolerance = 4e-3;
    EXPECT_LT(worst, kTolerance);
    std::printf("varying scalar          max RGBA error %.2e\n", worst);
  }
}

// One renderer, the transfer function and the opacity changed between frames: the HAPT table is
// rebuilt when (and only when) the transfer function changes, so each frame matches the reference
// of its own settings, and going back to the first transfer function gives its image again.
TEST_F(SingleTet, TransferFunctionEditsShowOnTheNextFrame) {
  mesh::TetMesh tet = kClassTwo;
  tet.scalar = {0.0, 1.0, 0.2, 0.8};
  const Camera camera = perspective({0.2f, -0.3f, 4}, {0, 0, 0.5f});
  OffscreenTarget target(kSize, kSize, GL_RGBA32F);
  Renderer renderer(tet);
  const std::vector<glm::vec4> rest = restPositions4(tet);
  const gl::Buffer positions(GLsizeiptr(rest.size() * sizeof(glm::vec4)), rest.data(), 0);
  RenderSettings red, blue, redDense;
  red.transfer = TransferFunction::fromControlPoints({{0.0f, {1, 0, 0, 1}}, {1.0f, {0, 0.2f, 1, 0.1f}}});
  red.opacityScale = 4.0f;
  blue = red;
  blue.transfer = TransferFunction::fromControlPoints({{0.0f, {0, 0, 1, 0.05f}}, {0.5f, {0, 1, 0, 0.9f}}, {1.0f, {1, 1, 1, 0.3f}}});
  redDense = red;
  redDense.opacityScale = 20.0f;  // no new table: the chord slices are dimensionless
  constexpr double kTolerance = 4e-3;  // as VaryingScalarMatchesSegmentIntegral
  std::vector<glm::vec4> first;
  for (const RenderSettings* settings : {&red, &blue, &redDense, &red}) {
    target.bind();
    renderer.draw(camera, positions, *settings);
    const std::vector<glm::vec4> image = target.readFloat();
    const test::ReferenceScene ref{tet.position, tet.tets, tet.scalar, settings->transfer, settings->opacityScale};
    const std::vector<glm::dvec4> expected = test::referenceImage(ref, camera);
    double worst = 0, changed = 0;
    for (std::size_t i = 0; i < image.size(); ++i)
      for (int c = 0; c < 4; ++c) {
        worst = std::max(worst, std::abs(double(image[i][c]) - expected[i][c]));
        if (!first.empty()) changed = std::max(changed, double(std::abs(image[i][c] - first[i][c])));
      }
    EXPECT_LT(worst, kTolerance);
    if (first.empty()) first = image;
    else if (settings == &red) EXPECT_EQ(changed, 0.0) << "the first transfer function again, another image";
    else EXPECT_GT(changed, 0.05) << "the edit did not show";
  }
}

// Without a dataset scalar, a simulation scalar buffer is used, normalised by the caller's range.
TEST_F(SingleTet, SimulationScalarBufferWithCallerRange) {
  const mesh::TetMesh tet = kClassTwo;  // no dataset scalar
  const std::vector<float> raw = {10.0f, 30.0f, 14.0f, 26.0f};
  const glm::vec2 range(10.0f, 30.0f);  // -> 0, 1, 0.2, 0.8
  RenderSettings settings;
  settings.transfer = TransferFunction::fromControlPoints({{0.0f, {1, 0, 0, 1}}, {1.0f, {0, 0.2f, 1, 0.1f}}});
  settings.opacityScale = 4.0f;
  settings.simulationRange = range;
  const Camera camera = ortho({0.5f, 3, 2}, {0, 0, 0.5f});
  OffscreenTarget target(kSize, kSize, GL_RGBA32F);
  Renderer renderer(tet);
  const std::vector<glm::vec4> rest = restPositions4(tet);
  const gl::Buffer positions(GLsizeiptr(rest.size() * sizeof(glm::vec4)), rest.data(), 0);
  const gl::Buffer simulation(GLsizeiptr(raw.size() * sizeof(float)), raw.data(), 0);
  target.bind();
  renderer.draw(camera, positions, simulation, settings);
  const std::vector<glm::vec4> image = target.readFloat();
  const test::ReferenceScene ref{tet.position, tet.tets, {0.0, 1.0, 0.2, 0.8}, settings.transfer, settings.opacityScale};
  const std::vector<glm::dvec4> expected = test::referenceImage(ref, camera);
  double worst = 0;
  for (std::size_t i = 0; i < image.size(); ++i)
    for (int c = 0; c < 4; ++c) worst = std::max(worst, std::abs(double(image[i][c]) - expected[i][c]));
  constexpr double kTolerance = 4e-3;  // as in VaryingScalarMatchesSegmentIntegral
  EXPECT_LT(worst, kTolerance);
}

// autoRange: the GPU finds the range itself. Positive values map [0, max] (min(0, low)), so the
// image equals the caller-range image with (0, max); a negative low maps [low, max]; the range
// arrives for the legend without a wait (polled after the GPU finished); NaN values are skipped.
TEST_F(SingleTet, AutoRangeMapsWhatTheGpuFinds) {
  const mesh::TetMesh tet = kClassTwo;
  RenderSettings settings;
  settings.transfer = TransferFunction::fromControlPoints({{0.0f, {1, 0, 0, 1}}, {1.0f, {0, 0.2f, 1, 0.1f}}});
  settings.opacityScale = 4.0f;
  const Camera camera = ortho({0.5f, 3, 2}, {0, 0, 0.5f});
  OffscreenTarget target(kSize, kSize, GL_RGBA32F);
  Renderer renderer(tet);
  const std::vector<glm::vec4> rest = restPositions4(tet);
  const gl::Buffer positions(GLsizeiptr(rest.size() * sizeof(glm::vec4)), rest.data(), 0);
  target.bind();
  for (const auto& [raw, expectedRange] :
       {std::pair{std::vector<float>{10.0f, 30.0f, 14.0f, 26.0f}, glm::vec2(0.0f, 30.0f)},
        std::pair{std::vector<float>{-5.0f, 30.0f, NAN, 26.0f}, glm::vec2(-5.0f, 30.0f)}}) {
    const gl::Buffer simulation(GLsizeiptr(raw.size() * sizeof(float)), raw.data(), 0);
    std::vector<float> clean = raw;
    for (float& v : clean) v = std::isnan(v) ? expectedRange.x : v;  // what the manual draw sees instead
    const gl::Buffer cleaned(GLsizeiptr(clean.size() * sizeof(float)), clean.data(), 0);
    settings.autoRange = false;
    settings.simulationRange = expectedRange;
    renderer.draw(camera, positions, cleaned, settings);
    const std::vector<glm::vec4> expected = target.readFloat();
    settings.autoRange = true;
    settings.simulationRange = {1e6f, 2e6f};  // ignored
    renderer.draw(camera, positions, simulation, settings);
    const std::vector<glm::vec4> image = target.readFloat();
    double worst = 0;
    for (std::size_t i = 0; i < image.size(); ++i)
      for (int c = 0; c < 4; ++c) worst = std::max(worst, std::abs(double(image[i][c]) - double(expected[i][c])));
    EXPECT_LT(worst, 1e-6) << "range " << expectedRange.x << " " << expectedRange.y;
    glFinish();
    renderer.draw(camera, positions, simulation, settings);  // polls: the previous frame's range has arrived
    ASSERT_TRUE(renderer.shownRange().has_value());
    EXPECT_EQ(*renderer.shownRange(), expectedRange);
  }
  settings.autoRange = false;
  renderer.draw(camera, positions, settings);
  EXPECT_FALSE(renderer.shownRange().has_value());  // a manual frame shows no GPU range
}

// GpuSolver's layout: 12 floats per point, the scalar at float 3 (or 7). Drawing through the
// strided view must give exactly the image of the packed buffer, whatever the other floats hold.
TEST_F(SingleTet, StridedSimulationScalarsEqualPackedOnes) {
  const mesh::TetMesh tet = kClassTwo;
  const std::vector<float> raw = {10.0f, 30.0f, 14.0f, 26.0f};
  RenderSettings settings;
  settings.transfer = TransferFunction::fromControlPoints({{0.0f, {1, 0, 0, 1}}, {1.0f, {0, 0.2f, 1, 0.1f}}});
  settings.opacityScale = 4.0f;
  settings.simulationRange = {10.0f, 30.0f};
  const Camera camera = ortho({0.5f, 3, 2}, {0, 0, 0.5f});
  OffscreenTarget target(kSize, kSize, GL_RGBA32F);
  Renderer renderer(tet);
  const std::vector<glm::vec4> rest = restPositions4(tet);
  const gl::Buffer positions(GLsizeiptr(rest.size() * sizeof(glm::vec4)), rest.data(), 0);
  const gl::Buffer packed(GLsizeiptr(raw.size() * sizeof(float)), raw.data(), 0);
  target.bind();
  renderer.draw(camera, positions, packed, settings);
  const std::vector<glm::vec4> expected = target.readFloat();
  for (const int offset : {3, 7}) {
    std::vector<float> interleaved(12 * raw.size(), 1e6f);  // out of range: any stray fetch shows
    for (std::size_t i = 0; i < raw.size(); ++i) interleaved[12 * i + std::size_t(offset)] = raw[i];
    const gl::Buffer strided(GLsizeiptr(interleaved.size() * sizeof(float)), interleaved.data(), 0);
    renderer.draw(camera, positions, ScalarView{&strided, 12, offset}, settings);
    const std::vector<glm::vec4> image = target.readFloat();
    ASSERT_EQ(image.size(), expected.size());
    int differing = 0;
    for (std::size_t i = 0; i < image.size(); ++i) differing += image[i] != expected[i] ? 1 : 0;
    EXPECT_EQ(differing, 0) << "offset " << offset;
  }
  renderer.draw(camera, positions, packed, settings);  // back to stride 1 after a strided draw
  EXPECT_EQ(target.readFloat(), expected);
  const gl::Buffer tooShort(GLsizeiptr(12 * 3 * sizeof(float)), nullptr, 0);
  EXPECT_THROW(renderer.draw(camera, positions, ScalarView{&tooShort, 12, 3}, settings), std::invalid_argument);
  EXPECT_THROW(renderer.draw(camera, positions, ScalarView{&packed, 1, 1}, settings), std::invalid_argument);
  EXPECT_THROW(renderer.draw(camera, positions, ScalarView{}, settings), std::invalid_argument);
}

// Gradient shading (RenderSettings::Lighting): the lit image equals the reference ray caster with
// the same per-tet factor (test::tetShade: the gradient of the tet's linear scalar, headlight along
// the view axis), and differs from the unlit one.
TEST_F(SingleTet, LightingMatchesShadedReference) {
  mesh::TetMesh tet = kClassTwo;
  tet.scalar = {0.0, 1.0, 0.2, 0.8};
  RenderSettings settings;
  settings.transfer = TransferFunction::fromControlPoints({{0.0f, {1, 0, 0, 1}}, {1.0f, {0, 0.2f, 1, 0.1f}}});
  settings.opacityScale = 4.0f;
  settings.lighting.enabled = true;
  settings.lighting.specular = 0.3f;
  Renderer renderer(tet);
  const std::vector<glm::vec4> rest = restPositions4(tet);
  const gl::Buffer positions(GLsizeiptr(rest.size() * sizeof(glm::vec4)), rest.data(), 0);
  const std::vector<float> distance = distanceToSurface(tet, boundaryFaces(tet));
  for (const Camera& camera : {perspective({0.2f, -0.3f, 4}, {0, 0, 0.5f}), ortho({0.5f, 3, 2}, {0, 0, 0.5f})}) {
    OffscreenTarget target(kSize, kSize, GL_RGBA32F);
    target.bind();
    renderer.draw(camera, positions, settings);
    const std::vector<glm::vec4> image = target.readFloat();
    test::ReferenceScene ref{tet.position, tet.tets, tet.scalar, settings.transfer, settings.opacityScale,
                             settings.lighting, {distance.begin(), distance.end()}};
    const std::vector<glm::dvec4> expected = test::referenceImage(ref, camera);
    ref.lighting.enabled = false;
    const std::vector<glm::dvec4> unlit = test::referenceImage(ref, camera);
    double worst = 0, shift = 0;
    for (std::size_t i = 0; i < image.size(); ++i)
      for (int c = 0; c < 3; ++c) {
        worst = std::max(worst, std::abs(double(image[i][c]) - expected[i][c]));
        shift = std::max(shift, std::abs(expected[i][c] - unlit[i][c]));
      }
    // As unlit (bilinear psi table, 4e-3); the per-tet factor adds float round-off only.
    constexpr double kTolerance = 4e-3;
    EXPECT_LT(worst, kTolerance);
    EXPECT_GT(shift, 0.05) << "the shading should change the image";
    std::printf("lit varying scalar      max RGB error %.2e (shading moved it by up to %.2f)\n", worst, shift);
  }
}

// A tet of uniform scalar whose distance-to-surface is flat too (all 4 vertices on the boundary)
// falls back to n = l: C -> C (ambient + diffuse) + specular, in closed form.
TEST_F(SingleTet, UniformScalarTetFallsBackToHeadOnNormal) {
  RenderSettings settings;
  settings.transfer = TransferFunction::fromControlPoints({{0.0f, glm::vec4(kColour, 1.0f)}});
  settings.opacityScale = kTau;
  settings.lighting.enabled = true;
  const Lighting& l = settings.lighting;
  const Camera camera = perspective({0.4f, 0.3f, 4}, {0, 0, 0.3f});
  OffscreenTarget target(kSize, kSize, GL_RGBA32F);
  Renderer renderer(kClassOne);
  const std::vector<glm::vec4> rest = restPositions4(kClassOne);
  const gl::Buffer positions(GLsizeiptr(rest.size() * sizeof(glm::vec4)), rest.data(), 0);
  target.bind();
  renderer.draw(camera, positions, settings);
  const std::vector<glm::vec4> image = target.readFloat();
  const std::array<glm::dvec3, 4> p{kClassOne.position[0], kClassOne.position[1], kClassOne.position[2],
                                    kClassOne.position[3]};
  double worst = 0;
  for (int y = 0; y < kSize; ++y)
    for (int x = 0; x < kSize; ++x) {
      const auto chord = test::intersectTet(test::pixelRay(camera, x, y), p, {0, 0, 0, 0});
      const double alpha = 1.0 - std::exp(-kTau * (chord ? chord->exit - chord->enter : 0.0));
      const double red = (kColour.r * (l.ambient + l.diffuse) + l.specular) * alpha;
      worst = std::max(worst, std::abs(double(image[std::size_t(y * kSize + x)].r) - red));
    }
  EXPECT_LT(worst, kAlphaTolerance);  // as the unlit single-tet tests
  std::printf("uniform-scalar lit tet  max red error %.2e\n", worst);
}

TEST_F(SingleTet, RejectsShortPositionBuffer) {
  Renderer renderer(kClassOne);
  const gl::Buffer tooSmall(16, nullptr, 0);
  OffscreenTarget target(8, 8);
  target.bind();
  EXPECT_THROW(renderer.draw(ortho({0, 0, 5}, {0, 0, 0}), tooSmall, RenderSettings{}), std::invalid_argument);
}

TEST(RendererConstruction, RejectsMeshWithoutTetsOrWithBadIndex) {
  mesh::TetMesh empty;
  EXPECT_THROW(Renderer{empty}, std::invalid_argument);
  mesh::TetMesh bad = kClassOne;
  bad.tets[0].w = 7;
  EXPECT_THROW(Renderer{bad}, std::invalid_argument);
}
