// Tests src/render/renderer.cpp on whole meshes (spx, liver): the HAPT image matches the CPU
// reference ray caster (exact chords, same transfer function and segment integral, exact per-ray
// order) in mean absolute error, is not empty, and follows a GPU-side deformation on the next
// frame. Also writes the documentation images (to $MFEM_RENDER_IMAGE_DIR when set).
#include "datasets.h"
#include "gl_fixture.h"
#include "mesh/load_mesh.h"
#include "reference_ray_caster.h"
#include "render/mesh_features.h"
#include "render/offscreen.h"
#include "render/renderer.h"

#include <cmath>
#include <cstdio>
#include <cstdlib>

using namespace mfem;
using namespace mfem::render;

namespace {

constexpr int kSize = 128;

struct ImageStats {
  double meanAbsError = 0;  // per channel, over covered pixels (either image's alpha > 0.01)
  double maxAbsError = 0, coverage = 0, alphaVariance = 0;
};

std::vector<double> normalisedScalar(const mesh::TetMesh& m) {
  if (m.scalar.empty()) {
    const std::vector<float> d = distanceToSurface(m, boundaryFaces(m));
    return {d.begin(), d.end()};
  }
  const auto [lo, hi] = std::minmax_element(m.scalar.begin(), m.scalar.end());
  std::vector<double> s;
  for (double v : m.scalar) s.push_back(*hi > *lo ? (double(float(v)) - float(*lo)) / (float(*hi) - float(*lo)) : 0.0);
  return s;
}

ImageStats compare(const std::vector<glm::vec4>& gpu, const std::vector<glm::dvec4>& cpu) {
  ImageStats s;
  double meanAlpha = 0;
  std::size_t covered = 0;
  for (std::size_t i = 0; i < gpu.size(); ++i) {
    if (gpu[i].a <= 0.01f && cpu[i].a <= 0.01) continue;
    ++covered;
    for (int c = 0; c < 4; ++c) {
      const double e = std::abs(double(gpu[i][c]) - cpu[i][c]);
      s.meanAbsError += e / 4.0;
      s.maxAbsError = std::max(s.maxAbsError, e);
    }
  }
  s.meanAbsError /= double(std::max<std::size_t>(covered, 1));
  for (std::size_t i = 0; i < gpu.size(); ++i) {
    if (gpu[i].a > 0.02f) s.coverage += 1.0 / double(gpu.size());
    meanAlpha += gpu[i].a / double(gpu.size());
  }
  for (const glm::vec4& p : gpu) s.alphaVariance += (p.a - meanAlpha) * (p.a - meanAlpha) / double(gpu.size());
  return s;
}

struct Scene {
  mesh::TetMesh mesh;
  RenderSettings settings;
  glm::vec3 lo, hi;
};

Scene loadScene(const std::filesystem::path& file) {
  Scene s{mesh::loadMesh(file), {}, {}, {}};
  std::tie(s.lo, s.hi) = restBounds(s.mesh);
  s.settings.transfer = preset(TransferPreset::Rainbow);
  s.settings.opacityScale = 6.0f / glm::length(s.hi - s.lo);  // a few optical depths across the mesh
  return s;
}

ImageStats renderAgainstReference(Renderer& renderer, const Scene& scene, const gl::Buffer& positions,
                                  const std::vector<glm::dvec3>& moved, const Camera& camera,
                                  std::vector<glm::vec4>* image = nullptr) {
  OffscreenTarget target(kSize, kSize, GL_RGBA32F);
  target.bind();
  renderer.draw(camera, positions, scene.settings);
  const std::vector<glm::vec4> gpu = target.readFloat();
  const std::vector<float> distance = distanceToSurface(scene.mesh, boundaryFaces(scene.mesh));
  const test::ReferenceScene ref{moved, scene.mesh.tets, normalisedScalar(scene.mesh), scene.settings.transfer,
                                 scene.settings.opacityScale, scene.settings.lighting, {distance.begin(), distance.end()}};
  if (image) *image = gpu;
  return compare(gpu, test::referenceImage(ref, camera));
}

// Errors against the reference. The GPU composites tets in centroid order, which can misorder
// neighbours along a ray (the reference orders exact chords), samples psi from a 128^2 table and
// works in float: measured mean <= 2.4e-4 (liver) and max <= 0.052 (deformed spx). Drawing
// front to back instead measured mean 2.1e-3 to 1.7e-2 and max up to 0.39.
constexpr double kMeanAbsErrorBound = 1e-3;
constexpr double kMaxAbsErrorBound = 0.1;
constexpr double kMinCoverage = 0.10;    // the fitted mesh fills well over a tenth of the image
constexpr double kMinAlphaVariance = 1e-3;  // not a flat fill

void expectMatchesReference(const char* name, const ImageStats& s) {
  std::printf("%-28s MAE %.2e  max %.3f  coverage %.2f  alpha variance %.4f\n", name, s.meanAbsError,
              s.maxAbsError, s.coverage, s.alphaVariance);
  EXPECT_LT(s.meanAbsError, kMeanAbsErrorBound) << name;
  EXPECT_LT(s.maxAbsError, kMaxAbsErrorBound) << name;
  EXPECT_GT(s.coverage, kMinCoverage) << name;
  EXPECT_GT(s.alphaVariance, kMinAlphaVariance) << name;
}

void checkDataset(const char* name, const std::filesystem::path& file) {
  const Scene scene = loadScene(file);
  Renderer renderer(scene.mesh);
  const std::vector<glm::vec4> rest = restPositions4(scene.mesh);
  const gl::Buffer positions(GLsizeiptr(rest.size() * sizeof(glm::vec4)), rest.data(), 0);
  for (bool persp : {false, true})
    for (const glm::vec3& d : {glm::vec3(0, 0, -1), glm::vec3(1, -0.4f, 0.3f)}) {
      const Camera camera = fitToBounds(scene.lo, scene.hi, d, {kSize, kSize}, {persp});
      const std::string what = std::string(name) + (persp ? " perspective" : " orthographic") +
                               (d.x != 0.0f ? " oblique" : " front");
      expectMatchesReference(what.c_str(), renderAgainstReference(renderer, scene, positions, scene.mesh.position, camera));
    }
}

class RendererDatasets : public test::GlTest {};

}  // namespace

TEST_F(RendererDatasets, SpxMatchesReferenceRayCaster) {
  MFEM_REQUIRE_SHARED("spx/spx.vtk", file);
  checkDataset("spx", file);
}

TEST_F(RendererDatasets, LiverMatchesReferenceRayCaster) {
  MFEM_REQUIRE_SHARED("liver/liver.msh", file);
  checkDataset("liver", file);
}

// Gradient shading against the reference with the same per-tet factor: the liver's own scalar
// (distance to the surface, whose gradient is the inward normal), then a uniform simulation scalar,
// where every tet falls back to the distance gradient. Same bounds as unlit: a tet's factor is a
// smooth function of its vertices, so centroid misorder and the psi table dominate as before.
TEST_F(RendererDatasets, LightingMatchesShadedReference) {
  MFEM_REQUIRE_SHARED("liver/liver.msh", file);
  Scene scene = loadScene(file);
  scene.settings.lighting.enabled = true;
  Renderer renderer(scene.mesh);
  const std::vector<glm::vec4> rest = restPositions4(scene.mesh);
  const gl::Buffer positions(GLsizeiptr(rest.size() * sizeof(glm::vec4)), rest.data(), 0);
  for (bool persp : {false, true}) {
    const Camera camera = fitToBounds(scene.lo, scene.hi, {1, -0.4f, 0.3f}, {kSize, kSize}, {persp});
    expectMatchesReference(persp ? "liver lit perspective" : "liver lit orthographic",
                           renderAgainstReference(renderer, scene, positions, scene.mesh.position, camera));
  }
  const std::vector<float> uniform(scene.mesh.position.size(), 0.5f);
  const gl::Buffer simulation(GLsizeiptr(uniform.size() * sizeof(float)), uniform.data(), 0);
  scene.settings.scalar = ScalarSource::Simulation;
  const Camera camera = fitToBounds(scene.lo, scene.hi, {1, -0.4f, 0.3f}, {kSize, kSize}, {true});
  OffscreenTarget target(kSize, kSize, GL_RGBA32F);
  target.bind();
  renderer.draw(camera, positions, simulation, scene.settings);
  const std::vector<float> distance = distanceToSurface(scene.mesh, boundaryFaces(scene.mesh));
  const test::ReferenceScene ref{scene.mesh.position, scene.mesh.tets, std::vector<double>(uniform.size(), 0.5),
                                 scene.settings.transfer, scene.settings.opacityScale, scene.settings.lighting,
                                 {distance.begin(), distance.end()}};
  const ImageStats s = compare(target.readFloat(), test::referenceImage(ref, camera));
  expectMatchesReference("liver lit uniform scalar", s);
}

// Nearest boundary face along the ray (Moller-Trumbore, double): its index, or -1 where none.
int nearestFace(const test::Ray& ray, const std::vector<glm::dvec3>& p, const std::vector<glm::uvec3>& faces) {
  double best = 1e300;
  int hit = -1;
  for (std::size_t f = 0; f < faces.size(); ++f) {
    const glm::dvec3 a = p[faces[f].x], e1 = p[faces[f].y] - a, e2 = p[faces[f].z] - a;
    const glm::dvec3 q = glm::cross(ray.direction, e2);
    const double det = glm::dot(e1, q);
    if (std::abs(det) < 1e-300) continue;
    const glm::dvec3 o = ray.origin - a;
    const double u = glm::dot(o, q) / det, v = glm::dot(ray.direction, glm::cross(o, e1)) / det;
    const double t = glm::dot(e2, glm::cross(o, e1)) / det;
    if (u >= 0 && v >= 0 && u + v <= 1 && t > 0 && t < best) best = t, hit = int(f);
  }
  return hit;
}

// Mode::VolumeSurface = the volume image with the nearest boundary face blended over it:
// overlay = (c.rgb light a, a) + (1 - a) volume, light = 0.25 + 0.75 |n.v| (Mode::Surface's
// headlight), at every pixel whose 3 x 3 neighbourhood sees one face (edge pixels mix faces in the
// derivative quad and in coverage); pixels that see no face keep the volume image exactly.
TEST_F(RendererDatasets, VolumeSurfaceBlendsTheNearestFaceOverTheVolume) {
  MFEM_REQUIRE_SHARED("liver/liver.msh", file);
  Scene scene = loadScene(file);
  Renderer renderer(scene.mesh);
  const std::vector<glm::vec4> rest = restPositions4(scene.mesh);
  const gl::Buffer positions(GLsizeiptr(rest.size() * sizeof(glm::vec4)), rest.data(), 0);
  const Camera camera = fitToBounds(scene.lo, scene.hi, {1, -0.4f, 0.3f}, {kSize, kSize}, {true});
  OffscreenTarget target(kSize, kSize, GL_RGBA32F);
  target.bind();
  renderer.draw(camera, positions, scene.settings);
  const std::vector<glm::vec4> volume = target.readFloat();
  scene.settings.mode = Mode::VolumeSurface;
  renderer.draw(camera, positions, scene.settings);
  const std::vector<glm::vec4> overlay = target.readFloat();
  const std::vector<glm::uvec3> faces = boundaryFaces(scene.mesh);
  std::vector<int> face(volume.size());
  for (int y = 0; y < kSize; ++y)
    for (int x = 0; x < kSize; ++x)
      face[std::size_t(y * kSize + x)] = nearestFace(test::pixelRay(camera, x, y), scene.mesh.position, faces);
  const glm::dvec4 c = scene.settings.overlayColour;
  double worst = 0;
  int shaded = 0, bare = 0, changedBare = 0;
  for (int y = 1; y + 1 < kSize; ++y)
    for (int x = 1; x + 1 < kSize; ++x) {
      const std::size_t i = std::size_t(y * kSize + x);
      bool interior = true;
      for (int dy = -1; dy <= 1; ++dy)
        for (int dx = -1; dx <= 1; ++dx) interior = interior && face[std::size_t((y + dy) * kSize + x + dx)] == face[i];
      if (!interior) continue;
      if (face[i] < 0) {
        ++bare;
        changedBare += overlay[i] != volume[i] ? 1 : 0;
        continue;
      }
      const glm::uvec3 f = faces[std::size_t(face[i])];
      const glm::dvec3& p0 = scene.mesh.position[f.x];
      const glm::dvec3 n = glm::normalize(glm::cross(scene.mesh.position[f.y] - p0, scene.mesh.position[f.z] - p0));
      const double light = 0.25 + 0.75 * std::abs(glm::dot(n, test::pixelRay(camera, x, y).direction));
      const glm::dvec4 expected = glm::dvec4(glm::dvec3(c) * light * c.a, c.a) + (1.0 - c.a) * glm::dvec4(volume[i]);
      for (int k = 0; k < 4; ++k) worst = std::max(worst, std::abs(double(overlay[i][k]) - expected[k]));
      ++shaded;
    }
  // Float derivative normals (dFdx, dFdy of the eye point) and float blending: measured 1.7e-6.
  constexpr double kOverlayTolerance = 1e-4;
  constexpr int kMinShaded = 500;  // measured 1229 interior face pixels (liver.msh has large faces)
  std::printf("volume + surface: %d face pixels, max RGBA error %.2e; %d bare pixels, %d changed\n", shaded, worst,
              bare, changedBare);
  EXPECT_LT(worst, kOverlayTolerance);
  EXPECT_GT(shaded, kMinShaded);
  EXPECT_GT(bare, kMinShaded);  // background around the mesh
  EXPECT_EQ(changedBare, 0);
}

TEST_F(RendererDatasets, DeformedPositionsShowUpOnTheNextFrame) {
  MFEM_REQUIRE_SHARED("spx/spx.vtk", file);
  const Scene scene = loadScene(file);
  Renderer renderer(scene.mesh);
  std::vector<glm::vec4> current = restPositions4(scene.mesh);
  const gl::Buffer positions(GLsizeiptr(current.size() * sizeof(glm::vec4)), current.data(), GL_DYNAMIC_STORAGE_BIT);
  const Camera camera = fitToBounds(scene.lo, scene.hi, {0.2f, -0.3f, -1}, {kSize, kSize}, {true});
  std::vector<glm::vec4> before, after;
  renderAgainstReference(renderer, scene, positions, scene.mesh.position, camera, &before);
  // Bend: shear x by a quadratic in y (a GPU buffer update, as the solver's output would be).
  const glm::vec3 centre = 0.5f * (scene.lo + scene.hi);
  const float extent = glm::length(scene.hi - scene.lo);
  std::vector<glm::dvec3> moved;
  for (glm::vec4& p : current) {
    const float y = (p.y - centre.y) / extent;
    p.x += 0.6f * extent * y * y;
    p.z += 0.2f * extent * y;
    moved.emplace_back(glm::vec3(p));
  }
  glNamedBufferSubData(positions.id(), 0, GLsizeiptr(current.size() * sizeof(glm::vec4)), current.data());
  const ImageStats s = renderAgainstReference(renderer, scene, positions, moved, camera, &after);
  expectMatchesReference("spx deformed", s);
  double change = 0;
  for (std::size_t i = 0; i < before.size(); ++i) change += std::abs(before[i].a - after[i].a) / double(before.size());
  constexpr double kMinChange = 0.005;  // a stale frame gives exactly 0; the bend measured 0.015
  EXPECT_GT(change, kMinChange) << "the frame after the update still shows the rest shape";
}

TEST_F(RendererDatasets, WritesDocumentationImages) {
  MFEM_REQUIRE_SHARED("spx/spx.vtk", spxFile);
  MFEM_REQUIRE_SHARED("liver/liver.msh", liverFile);
  const char* env = std::getenv("MFEM_RENDER_IMAGE_DIR");
  const std::filesystem::path dir = env ? env : std::filesystem::path(MFEM_BINARY_DIR) / "render-images";
  std::filesystem::create_directories(dir);
  constexpr int kImage = 256;
  for (const auto& [name, file] : {std::pair{"spx", spxFile}, std::pair{"liver", liverFile}}) {
    Scene scene = loadScene(file);
    scene.settings.background = {0.08f, 0.08f, 0.1f, 1.0f};
    Renderer renderer(scene.mesh);
    const std::vector<glm::vec4> rest = restPositions4(scene.mesh);
    const gl::Buffer positions(GLsizeiptr(rest.size() * sizeof(glm::vec4)), rest.data(), 0);
    const Camera camera = fitToBounds(scene.lo, scene.hi, {0.4f, -0.3f, -1}, {kImage, kImage}, {true});
    OffscreenTarget target(kImage, kImage);
    for (const auto& [mode, suffix] : {std::pair{Mode::Volume, "volume"}, std::pair{Mode::Surface, "surface"},
                                       std::pair{Mode::Wireframe, "wireframe"}, std::pair{Mode::Points, "points"},
                                       std::pair{Mode::VolumeSurface, "volume-surface"}}) {
      scene.settings.mode = mode;
      scene.settings.lineColour = {0.85f, 0.9f, 1.0f, name == std::string("spx") ? 0.2f : 0.6f};
      target.bind();
      renderer.draw(camera, positions, scene.settings);
      const std::vector<unsigned char> rgba = target.readRgba8TopDown();
      long differing = 0;  // pixels unlike the background
      for (std::size_t i = 0; i < rgba.size(); i += 4) differing += std::abs(int(rgba[i]) - 20) + std::abs(int(rgba[i + 1]) - 20) > 16;
      // Points cover little (liver.msh has 181 vertices); the other modes fill the silhouette.
      const long minDiffering = mode == Mode::Points ? kImage * kImage / 200 : kImage * kImage / 20;
      EXPECT_GT(differing, minDiffering) << name << " " << suffix << " is (nearly) blank";
      writePng(dir / (std::string(name) + "-" + suffix + ".png"), kImage, kImage, rgba);
    }
    scene.settings.mode = Mode::Volume;
    scene.settings.lighting.enabled = true;
    target.bind();
    renderer.draw(camera, positions, scene.settings);
    writePng(dir / (std::string(name) + "-volume-lit.png"), kImage, kImage, target.readRgba8TopDown());
  }
}
