#include "sim/gpu/static_data.h"

#include "sim/core/stiffness_rows.h"

#include <bit>
#include <stdexcept>
#include <string>

namespace mfem::sim::gpu {
namespace {

template <class T>
TextureBuffer makeTextureBuffer(const std::vector<T>& texels, GLenum format, const char* label) {
  TextureBuffer t;
  // An empty pair list still needs a valid (non-zero size) buffer to view.
  const std::vector<T> one(1);
  const std::vector<T>& src = texels.empty() ? one : texels;
  t.buffer = gl::Buffer(GLsizeiptr(src.size() * sizeof(T)), src.data());
  t.buffer.label(label);
  t.view = gl::Texture::bufferView(t.buffer, format);
  return t;
}

std::vector<glm::uvec4> pairTexels(const std::vector<std::uint32_t>& index, const std::vector<core::Vec3>& d) {
  std::vector<glm::uvec4> texels(index.size());
  for (std::size_t e = 0; e < index.size(); ++e) {
    const glm::vec3 v(d[e]);
    texels[e] = {std::bit_cast<std::uint32_t>(v.x), std::bit_cast<std::uint32_t>(v.y),
                 std::bit_cast<std::uint32_t>(v.z), index[e]};
  }
  return texels;
}

std::vector<glm::vec4> restPositionMassTexels(const core::PointData& data) {
  std::vector<glm::vec4> b(data.size());
  for (std::size_t i = 0; i < data.size(); ++i) b[i] = glm::vec4(glm::vec3(data.restPosition[i]), float(data.mass[i]));
  return b;
}

std::vector<glm::vec4> supportFixedTexels(const core::PointData& data, const std::vector<std::uint8_t>& fixed) {
  std::vector<glm::vec4> c(data.size());
  for (std::size_t i = 0; i < data.size(); ++i) c[i] = glm::vec4(float(data.support[i]), fixed[i] ? 1.0f : 0.0f, 0, 0);
  return c;
}

// (weight, scale, guard, rest) per point; largestRow gets StiffnessRows::largest.
std::vector<glm::vec4> stiffnessRowTexels(const core::PointData& data, const std::vector<std::uint8_t>& fixed,
                                          double& largestRow) {
  const core::StiffnessRows rows = core::stiffnessRows(data, fixed);
  std::vector<glm::vec4> r(data.size());
  for (std::size_t i = 0; i < data.size(); ++i)
    r[i] = glm::vec4(float(rows.weight[i]), float(rows.scale[i]), float(rows.guard[i]), float(rows.rest[i]));
  largestRow = rows.largest;
  return r;
}

}  // namespace

StaticData uploadStaticData(const core::PointData& data, const std::vector<std::uint8_t>& fixed) {
  const std::size_t n = data.size();
  if (fixed.size() != n)
    throw std::invalid_argument("uploadStaticData: " + std::to_string(fixed.size()) + " fixed flags for " +
                                std::to_string(n) + " points");
  const GLint maxTexels = gl::getInteger(GL_MAX_TEXTURE_BUFFER_SIZE);
  if (data.neighbours.size() > std::size_t(maxTexels) || 3 * n > std::size_t(maxTexels))
    throw std::invalid_argument("uploadStaticData: " + std::to_string(data.neighbours.size()) +
                                " pairs exceed GL_MAX_TEXTURE_BUFFER_SIZE " + std::to_string(maxTexels));
  StaticData s;
  s.neighbours = makeTextureBuffer(pairTexels(data.neighbours, data.dij), GL_RGBA32UI, "static.neighbours");
  s.neighbourOffset = makeTextureBuffer(data.neighbourOffset, GL_R32UI, "static.neighbourOffset");
  s.reverse = makeTextureBuffer(pairTexels(data.reverseNeighbours, data.dkp), GL_RGBA32UI, "static.reverse");
  s.reverseOffset = makeTextureBuffer(data.reverseOffset, GL_R32UI, "static.reverseOffset");
  std::vector<glm::vec4> a(n), rest(n);
  for (std::size_t i = 0; i < n; ++i) {
    a[i] = glm::vec4(glm::vec3(data.di[i]), float(data.volume[i]));
    rest[i] = glm::vec4(glm::vec3(data.restPosition[i]), 0.0f);
  }
  s.selfVectorVolume = makeTextureBuffer(a, GL_RGBA32F, "static.selfVectorVolume");
  s.restPositionMass = makeTextureBuffer(restPositionMassTexels(data), GL_RGBA32F, "static.restPositionMass");
  s.supportFixed = makeTextureBuffer(supportFixedTexels(data, fixed), GL_RGBA32F, "static.supportFixed");
  s.stiffnessRows = makeTextureBuffer(stiffnessRowTexels(data, fixed, s.largestRow), GL_RGBA32F, "static.stiffnessRows");
  s.tetCorners = makeTextureBuffer(data.tets, GL_RGBA32UI, "static.tetCorners");
  s.rest = gl::Buffer(GLsizeiptr(rest.size() * sizeof(glm::vec4)), rest.data());
  s.rest.label("static.rest");
  for (const TextureBuffer* t : {&s.neighbours, &s.neighbourOffset, &s.reverse, &s.reverseOffset, &s.selfVectorVolume,
                                 &s.restPositionMass, &s.supportFixed, &s.stiffnessRows, &s.tetCorners})
    s.bytes += std::size_t(t->buffer.size());
  s.bytes += std::size_t(s.rest.size());
  return s;
}

TetData uploadTetData(const core::PointData& data) {
  const std::size_t tets = data.tets.size();
  const GLint maxTexels = gl::getInteger(GL_MAX_TEXTURE_BUFFER_SIZE);
  if (4 * tets > std::size_t(maxTexels))
    throw std::invalid_argument("uploadTetData: 4 x " + std::to_string(tets) + " tets exceed GL_MAX_TEXTURE_BUFFER_SIZE " +
                                std::to_string(maxTexels));
  std::vector<glm::vec4> gradientVolume(4 * tets);
  for (std::size_t t = 0; t < tets; ++t)
    for (std::size_t a = 0; a < 4; ++a)
      gradientVolume[4 * t + a] = glm::vec4(glm::vec3(data.tetGradient[t][a]), float(data.tetVolume[t]));
  const std::size_t pairs = data.tetPairs.size();
  if (2 * pairs > std::size_t(maxTexels))
    throw std::invalid_argument("uploadTetData: 2 x " + std::to_string(pairs) +
                                " tet pairs exceed GL_MAX_TEXTURE_BUFFER_SIZE " + std::to_string(maxTexels));
  std::vector<glm::vec4> pairData(2 * pairs);
  for (std::size_t e = 0; e < pairs; ++e) {
    pairData[2 * e] = glm::vec4(data.tetPairA[e]);
    pairData[2 * e + 1] = glm::vec4(data.tetPairC[e]);
  }
  const std::size_t shells = data.shellPoints.size();
  if (60 * shells > std::size_t(maxTexels))
    throw std::invalid_argument("uploadTetData: 60 x " + std::to_string(shells) +
                                " shell points exceed GL_MAX_TEXTURE_BUFFER_SIZE " + std::to_string(maxTexels));
  // Row a of each matrix in texels 3a .. 3a + 2 (10 entries, 2 zeros): the shader's products then
  // index nothing at run time.
  std::vector<glm::vec4> shellInverse(60 * shells, glm::vec4(0.0f));
  for (std::size_t r = 0; r < shells; ++r)
    for (std::size_t a = 0; a < 10; ++a)
      for (std::size_t m = 0; m < 10; ++m) {
        shellInverse[60 * r + 3 * a + m / 4][int(m % 4)] = float(data.shellInverse[r][10 * a + m]);
        shellInverse[60 * r + 30 + 3 * a + m / 4][int(m % 4)] = float(data.shellForceMatrix[r][10 * a + m]);
      }
  const std::vector<glm::vec4> shellStencil(data.shellBasis.begin(), data.shellBasis.end());
  TetData d;
  d.shellOffset = makeTextureBuffer(data.shellOffset, GL_R32UI, "static.shellOffset");
  d.shellStencilPoint = makeTextureBuffer(data.shellStencil, GL_R32UI, "static.shellStencilPoint");
  d.shellStencil = makeTextureBuffer(shellStencil, GL_RGBA32F, "static.shellStencil");
  d.shellInverse = makeTextureBuffer(shellInverse, GL_RGBA32F, "static.shellInverse");
  d.shellGatherOffset = makeTextureBuffer(data.shellGatherOffset, GL_R32UI, "static.shellGatherOffset");
  d.shellGather = makeTextureBuffer(data.shellGather, GL_RG32UI, "static.shellGather");
  d.gradientVolume = makeTextureBuffer(gradientVolume, GL_RGBA32F, "static.tetGradientVolume");
  d.pointTetOffset = makeTextureBuffer(data.pointTetOffset, GL_R32UI, "static.pointTetOffset");
  d.pointTets = makeTextureBuffer(data.pointTets, GL_R32UI, "static.pointTets");
  d.pairOffset = makeTextureBuffer(data.tetPairOffset, GL_R32UI, "static.tetPairOffset");
  d.pairs = makeTextureBuffer(data.tetPairs, GL_R32UI, "static.tetPairs");
  d.pairData = makeTextureBuffer(pairData, GL_RGBA32F, "static.tetPairData");
  for (const TextureBuffer* t : {&d.gradientVolume, &d.pointTetOffset, &d.pointTets, &d.pairOffset, &d.pairs, &d.pairData,
                                 &d.shellOffset, &d.shellStencilPoint, &d.shellStencil, &d.shellInverse,
                                 &d.shellGatherOffset, &d.shellGather})
    d.bytes += std::size_t(t->buffer.size());
  return d;
}

void updateMassAndFixed(StaticData& gpu, const core::PointData& data, const std::vector<std::uint8_t>& fixed) {
  const std::vector<glm::vec4> b = restPositionMassTexels(data), c = supportFixedTexels(data, fixed);
  glNamedBufferSubData(gpu.restPositionMass.buffer.id(), 0, GLsizeiptr(b.size() * sizeof(glm::vec4)), b.data());
  glNamedBufferSubData(gpu.supportFixed.buffer.id(), 0, GLsizeiptr(c.size() * sizeof(glm::vec4)), c.data());
  const std::vector<glm::vec4> r = stiffnessRowTexels(data, fixed, gpu.largestRow);
  glNamedBufferSubData(gpu.stiffnessRows.buffer.id(), 0, GLsizeiptr(r.size() * sizeof(glm::vec4)), r.data());
}

}  // namespace mfem::sim::gpu
