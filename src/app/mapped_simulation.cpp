#include "app/mapped_simulation.h"

#include "gl/shader.h"
#include "mesh/mesh_stats.h"

#include <algorithm>
#include <utility>

namespace mfem::app {
namespace {

constexpr GLuint kGroup = 256;  // map_vertices.comp's local_size_x

gl::Buffer vec4Buffer(std::size_t count, const void* data, GLbitfield flags, const char* label) {
  gl::Buffer b(GLsizeiptr(std::max<std::size_t>(count, 1) * 4 * sizeof(float)), data, flags);
  b.label(label);
  return b;
}

}  // namespace

MappedSimulation::MappedSimulation(std::unique_ptr<Simulation> inner, const mesh::TetMesh& render,
                                   mesh::TetMesh simulation, mesh::VertexMap map, bool hostCounted)
    : inner_(std::move(inner)),
      renderTets_(render.tets),
      renderRest_(render.position),
      simulation_(std::move(simulation)),
      map_(std::move(map)),
      hostCounted_(hostCounted) {}

MappedSimulation::~MappedSimulation() = default;

void MappedSimulation::step(const sim::Settings& settings, int maxSubsteps) {
  inner_->step(settings, maxSubsteps);
  positionsFresh_ = scalarsFresh_ = false;
}

void MappedSimulation::reset() {
  inner_->reset();
  positionsFresh_ = scalarsFresh_ = false;
}

void MappedSimulation::setPointScalar(PointScalar which) {
  inner_->setPointScalar(which);
  scalarsFresh_ = false;
}

void MappedSimulation::mapOnGpu(bool withScalar) {
  if (!gpu_) {
    gl::Program program = gl::buildProgram({{GL_COMPUTE_SHADER, "render/map_vertices.comp"}});
    std::vector<glm::vec4> weights(map_.size());
    for (std::size_t v = 0; v < map_.size(); ++v) weights[v] = glm::vec4(map_.weight[v]);
    gl::Buffer scalars(GLsizeiptr(std::max<std::size_t>(map_.size(), 1) * sizeof(float)), nullptr, 0);
    scalars.label("map.render.scalar");
    gpu_ = std::make_unique<Gpu>(Gpu{std::move(program), 0, 0, 0, 0, vec4Buffer(map_.size(), map_.point.data(), 0, "map.points"),
                                     vec4Buffer(map_.size(), weights.data(), 0, "map.weights"),
                                     vec4Buffer(map_.size(), nullptr, 0, "map.render.position"), std::move(scalars)});
    gpu_->count = gpu_->program.uniform("count");
    gpu_->mapScalar = gpu_->program.uniform("mapScalar");
    gpu_->stride = gpu_->program.uniform("scalarStride");
    gpu_->offset = gpu_->program.uniform("scalarOffset");
  }
  Gpu& g = *gpu_;
  // The inner buffers first: the CPU backend uploads its state when asked.
  const gl::Buffer& from = inner_->positionBuffer();
  const render::ScalarView view = withScalar ? inner_->scalarBuffer() : render::ScalarView{};
  const GLuint program = g.program.id();
  glUseProgram(program);
  glProgramUniform1ui(program, g.count, GLuint(map_.size()));
  glProgramUniform1i(program, g.mapScalar, withScalar ? 1 : 0);
  glBindBufferBase(GL_SHADER_STORAGE_BUFFER, 0, from.id());
  glBindBufferBase(GL_SHADER_STORAGE_BUFFER, 1, g.points.id());
  glBindBufferBase(GL_SHADER_STORAGE_BUFFER, 2, g.weights.id());
  glBindBufferBase(GL_SHADER_STORAGE_BUFFER, 3, g.positions.id());
  if (withScalar) {
    glProgramUniform1i(program, g.stride, view.stride);
    glProgramUniform1i(program, g.offset, view.offset);
    glBindBufferBase(GL_SHADER_STORAGE_BUFFER, 4, view.buffer->id());
    glBindBufferBase(GL_SHADER_STORAGE_BUFFER, 5, g.scalars.id());
  }
  glDispatchCompute(GLuint((map_.size() + kGroup - 1) / kGroup), 1, 1);
  // The renderer fetches both as texture buffers (and the surface pass as vertex attributes).
  glMemoryBarrier(GL_TEXTURE_FETCH_BARRIER_BIT | GL_VERTEX_ATTRIB_ARRAY_BARRIER_BIT | GL_SHADER_STORAGE_BARRIER_BIT);
  positionsFresh_ = true;
  scalarsFresh_ = scalarsFresh_ || withScalar;
}

const gl::Buffer& MappedSimulation::positionBuffer() {
  if (!positionsFresh_) mapOnGpu(false);
  return gpu_->positions;
}

render::ScalarView MappedSimulation::scalarBuffer() {
  if (!scalarsFresh_) mapOnGpu(true);
  return {&gpu_->scalars, 1, 0};
}

std::optional<std::size_t> MappedSimulation::invertedTets() const {
  if (!hostCounted_) return std::nullopt;  // the GPU's meter counts simulation tets: not shown for the rendered mesh
  return mesh::invertedTets(renderTets_, mesh::mapPositions(map_, inner_->readPositions()));
}

Summary MappedSimulation::summary() {
  Summary s = inner_->summary();  // the simulation points' kinetic energy
  const std::vector<glm::dvec3> x = readPositions();
  s.maxDisplacement = 0.0;  // of what the user sees: the rendered vertices
  for (std::size_t v = 0; v < x.size(); ++v) s.maxDisplacement = std::max(s.maxDisplacement, glm::length(x[v] - renderRest_[v]));
  s.invertedTets = mesh::invertedTets(renderTets_, x);
  return s;
}

std::vector<glm::dvec3> MappedSimulation::readPositions() { return mesh::mapPositions(map_, inner_->readPositions()); }

PointFields MappedSimulation::readPointFields(const std::vector<glm::dvec3>& position) {
  const PointFields f = inner_->readPointFields(inner_->readPositions());
  return pointFields(renderRest_, position, mesh::mapScalars(map_, f.strainEnergy), mesh::mapScalars(map_, f.vonMises),
                     mesh::mapScalars(map_, f.detF));
}

}  // namespace mfem::app
