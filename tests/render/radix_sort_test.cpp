// Tests src/render/radix_sort.cpp: the GPU permutation equals std::stable_sort of the indices by
// key (ties in index order), for random keys, heavy ties, sizes that are not block multiples, and
// for the renderer's own depth keys of the spx mesh from several views.
#include "datasets.h"
#include "gl_fixture.h"
#include "mesh/load_mesh.h"
#include "render/camera.h"
#include "render/mesh_features.h"
#include "render/offscreen.h"
#include "render/radix_sort.h"
#include "render/renderer.h"

#include <algorithm>
#include <numeric>
#include <random>

using namespace mfem;
using namespace mfem::render;

namespace {

std::vector<std::uint32_t> readBack(const gl::Buffer& buffer, std::size_t count) {  // test-only
  std::vector<std::uint32_t> out(count);
  glGetNamedBufferSubData(buffer.id(), 0, GLsizeiptr(count * 4), out.data());
  return out;
}

std::vector<std::uint32_t> stableOrder(const std::vector<std::uint32_t>& keys) {
  std::vector<std::uint32_t> order(keys.size());
  std::iota(order.begin(), order.end(), 0u);
  std::stable_sort(order.begin(), order.end(), [&](std::uint32_t a, std::uint32_t b) { return keys[a] < keys[b]; });
  return order;
}

// First index where the GPU order differs from the reference, or -1.
long firstMismatch(const std::vector<std::uint32_t>& keys) {
  RadixSort sorter(std::uint32_t(keys.size()));
  glNamedBufferSubData(sorter.keys().id(), 0, GLsizeiptr(keys.size() * 4), keys.data());
  sorter.sort();
  const std::vector<std::uint32_t> gpu = readBack(sorter.order(), keys.size());
  const std::vector<std::uint32_t> cpu = stableOrder(keys);
  const auto m = std::mismatch(gpu.begin(), gpu.end(), cpu.begin());
  return m.first == gpu.end() ? -1 : long(m.first - gpu.begin());
}

class RadixSortTest : public test::GlTest {};

}  // namespace

TEST_F(RadixSortTest, MillionRandomKeysMatchStableSort) {
  std::mt19937 rng(7);
  std::vector<std::uint32_t> keys(1'000'000);
  for (auto& k : keys) k = rng();
  EXPECT_EQ(firstMismatch(keys), -1);
}

TEST_F(RadixSortTest, HeavyTiesKeepIndexOrder) {
  std::mt19937 rng(11);
  std::vector<std::uint32_t> keys(54'321);  // not a multiple of the 1024-element block
  for (auto& k : keys) k = (rng() % 5u) << (rng() % 2 ? 28 : 3);
  EXPECT_EQ(firstMismatch(keys), -1);
}

TEST_F(RadixSortTest, TinyAndSingleElement) {
  EXPECT_EQ(firstMismatch({42u}), -1);
  EXPECT_EQ(firstMismatch({3u, 1u, 2u, 1u, 0xffffffffu, 0u, 3u}), -1);
  EXPECT_THROW(RadixSort(0), std::invalid_argument);
}

TEST_F(RadixSortTest, SpxDepthKeysSortBackToFrontFromSeveralViews) {
  MFEM_REQUIRE_SHARED("spx/spx.vtk", file);
  const mesh::TetMesh spx = mesh::loadMesh(file);
  Renderer renderer(spx);
  const std::vector<glm::vec4> rest = restPositions4(spx);
  const gl::Buffer positions(GLsizeiptr(rest.size() * sizeof(glm::vec4)), rest.data(), 0);
  const auto [lo, hi] = restBounds(spx);
  OffscreenTarget target(32, 32);
  target.bind();
  const glm::vec3 directions[] = {{0, 0, -1}, {1, 0.3f, 0.2f}, {-0.3f, -1, 0.5f}, {0.5f, 0.5f, 0.5f}};
  for (const glm::vec3& d : directions)
    for (bool persp : {false, true}) {
      const Camera camera = fitToBounds(lo, hi, d, {32, 32}, {persp});
      renderer.draw(camera, positions, RenderSettings{});
      const std::vector<std::uint32_t> keys = readBack(renderer.sorter().keys(), spx.tets.size());
      const std::vector<std::uint32_t> order = readBack(renderer.sorter().order(), spx.tets.size());
      // keys() is sorted in place: recover each tet's key through the order, then compare.
      std::vector<std::uint32_t> keyOfTet(keys.size());
      for (std::size_t r = 0; r < order.size(); ++r) keyOfTet[order[r]] = keys[r];
      ASSERT_TRUE(std::is_sorted(keys.begin(), keys.end()));
      EXPECT_EQ(order, stableOrder(keyOfTet)) << "view " << d.x << "," << d.y << "," << d.z;
      // Back to front: the first tet drawn is farther from the eye than the last one.
      auto depth = [&](std::uint32_t t) {
        glm::dvec3 c(0.0);
        for (int i = 0; i < 4; ++i) c += spx.position[spx.tets[t][i]];
        const glm::vec3 eye = glm::vec3(camera.view * glm::vec4(glm::vec3(c * 0.25), 1.0f));
        return persp ? glm::length(eye) : -eye.z;
      };
      EXPECT_GT(depth(order.front()), depth(order.back()));
    }
}
