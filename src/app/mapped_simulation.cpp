#include "app/mapped_simulation.h"

#include "app/gpu_simulation.h"
#include "gl/shader.h"
#include "mesh/mesh_stats.h"
#include "sim/gpu/layout.h"
#include "sim/gpu/records.h"

#include <algorithm>
#include <cstddef>
#include <utility>

namespace mfem::app {
namespace {

constexpr GLuint kGroup = 256;  // map_vertices.comp's local_size_x
constexpr std::size_t kStatusWords = sizeof(sim::gpu::StatusWords) / sizeof(std::uint32_t);

gl::Buffer vec4Buffer(std::size_t count, const void* data, GLbitfield flags, const char* label) {
  gl::Buffer b(GLsizeiptr(std::max<std::size_t>(count, 1) * 4 * sizeof(float)), data, flags);
  b.label(label);
  return b;
}

}  // namespace

MappedSimulation::MappedSimulation(std::unique_ptr<Simulation> inner, const mesh::TetMesh& render,
                                   mesh::TetMesh simulation, mesh::VertexMap map)
    : inner_(std::move(inner)),
      cpu_(dynamic_cast<CpuSimulation*>(inner_.get())),
      renderTets_(render.tets),
      renderRest_(render.position),
      simulation_(std::move(simulation)),
      map_(std::move(map)) {
  if (cpu_) cpu_->solver().pickAmong(&map_);  // the press grabs a rendered vertex; the destructor takes it back
  else makeGpu();  // the GPU backend has a context: the meter's mapped staging exists before any frame
}

MappedSimulation::~MappedSimulation() {  // our map and textures go first
  if (cpu_) cpu_->solver().pickAmong(nullptr);
  else if (auto* gpu = dynamic_cast<GpuSimulation*>(inner_.get())) gpu->solver().pickAmong({});
}

void MappedSimulation::step(const sim::Settings& settings, int maxSubsteps) {
  inner_->step(settings, maxSubsteps);
  mapped_ = scalarsMapped_ = false;
}

void MappedSimulation::reset() {
  inner_->reset();
  mapped_ = scalarsMapped_ = false;
}

void MappedSimulation::setPointScalar(PointScalar which) {
  inner_->setPointScalar(which);
  scalarsMapped_ = scalarsMapped_ && which == scalar_;
  scalar_ = which;
}

void MappedSimulation::setPickRay(const glm::vec3& origin, const glm::vec3& dir, bool down) {
  // The GPU backend's press searches what is on screen: this state's mapped vertices (the CPU
  // backend maps its own positions at the press).
  if (!cpu_ && down && !mapped_) mapOnGpu(false);
  inner_->setPickRay(origin, dir, down);
}

void MappedSimulation::makeGpu() {
  gpu_ = std::make_unique<Gpu>();
  const GLbitfield written = cpu_ ? GL_DYNAMIC_STORAGE_BIT : 0;  // the CPU backend uploads, the GPU's pass writes
  gpu_->positions = vec4Buffer(map_.size(), nullptr, written, "map.render.position");
  gpu_->scalars = gl::Buffer(GLsizeiptr(std::max<std::size_t>(map_.size(), 1) * sizeof(float)), nullptr, written);
  gpu_->scalars.label("map.render.scalar");
  auto* gpu = dynamic_cast<GpuSimulation*>(inner_.get());
  if (!gpu) return;  // the CPU backend maps on the host: two uploads a frame
  gpu_->program = gl::buildProgram({{GL_COMPUTE_SHADER, "render/map_vertices.comp"}});
  gpu_->count = gpu_->program.uniform("count");
  gpu_->stride = gpu_->program.uniform("scalarStride");
  gpu_->offset = gpu_->program.uniform("scalarOffset");
  gpu_->withScalars = gpu_->program.uniform("withScalars");
  std::vector<glm::vec4> weights(map_.size());
  std::vector<std::uint32_t> carrier(map_.size());
  for (std::size_t v = 0; v < map_.size(); ++v) {
    weights[v] = glm::vec4(map_.weight[v]);
    carrier[v] = mesh::carrier(map_, v);
  }
  gpu_->points = vec4Buffer(map_.size(), map_.point.data(), 0, "map.points");
  gpu_->weights = vec4Buffer(map_.size(), weights.data(), 0, "map.weights");
  gpu_->carrier = gl::Buffer(GLsizeiptr(std::max<std::size_t>(carrier.size(), 1) * sizeof(std::uint32_t)), carrier.data(), 0);
  gpu_->carrier.label("map.render.carrier");
  gpu_->carrierView = gl::Texture::bufferView(gpu_->carrier, GL_R32UI);
  gpu_->positionView = gl::Texture::bufferView(gpu_->positions, GL_RGBA32F);
  gpu_->meter = gl::buildProgram({{GL_COMPUTE_SHADER, "sim/inverted.comp"}});
  gpu_->meterTets = gpu_->meter.uniform("tetCount");
  gpu_->tets = vec4Buffer(renderTets_.size(), renderTets_.data(), 0, "map.render.tets");
  gpu_->tetView = gl::Texture::bufferView(gpu_->tets, GL_RGBA32UI);
  gpu_->status = gl::Buffer(sizeof(sim::gpu::StatusWords), nullptr, 0);
  gpu_->status.label("map.render.status");
  gpu_->readback = std::make_unique<gl::StatusReadback>(kStatusWords, "map.render.status.staging");
  gpu->solver().pickAmong({&gpu_->positionView, GLsizei(map_.size()), &gpu_->carrierView});
}

void MappedSimulation::mapState(bool scalars) {
  if (cpu_) mapOnHost(scalars);
  else mapOnGpu(scalars);
}

void MappedSimulation::mapOnHost(bool scalars) {
  if (!gpu_) makeGpu();  // made on first draw: a headless CPU run has no context
  if (!mapped_) {
    const std::vector<glm::dvec3> x = mesh::mapPositions(map_, cpu_->solver().position());
    std::vector<glm::vec4> p(x.size());
    std::transform(x.begin(), x.end(), p.begin(), [](const glm::dvec3& v) { return glm::vec4(glm::vec3(v), 1.0f); });
    glNamedBufferSubData(gpu_->positions.id(), 0, GLsizeiptr(p.size() * sizeof(glm::vec4)), p.data());
    mapped_ = true;
  }
  if (scalars) {
    const std::vector<double> s = mesh::mapScalars(map_, cpu_->solver().scalar(scalar_));
    const std::vector<float> f(s.begin(), s.end());
    glNamedBufferSubData(gpu_->scalars.id(), 0, GLsizeiptr(f.size() * sizeof(float)), f.data());
    scalarsMapped_ = true;
  }
}

void MappedSimulation::mapOnGpu(bool scalars) {
  if (!gpu_) makeGpu();
  Gpu& g = *gpu_;
  const gl::Buffer& from = inner_->positionBuffer();
  const GLuint program = g.program.id();
  glUseProgram(program);
  glProgramUniform1ui(program, g.count, GLuint(map_.size()));
  glProgramUniform1i(program, g.withScalars, scalars ? 1 : 0);
  glBindBufferBase(GL_SHADER_STORAGE_BUFFER, 0, from.id());
  glBindBufferBase(GL_SHADER_STORAGE_BUFFER, 1, g.points.id());
  glBindBufferBase(GL_SHADER_STORAGE_BUFFER, 2, g.weights.id());
  glBindBufferBase(GL_SHADER_STORAGE_BUFFER, 3, g.positions.id());
  if (scalars) {
    const render::ScalarView view = inner_->scalarBuffer();  // may run the solver's energy passes first
    glUseProgram(program);
    glProgramUniform1i(program, g.stride, view.stride);
    glProgramUniform1i(program, g.offset, view.offset);
    glBindBufferBase(GL_SHADER_STORAGE_BUFFER, 4, view.buffer->id());
  } else {
    glBindBufferBase(GL_SHADER_STORAGE_BUFFER, 4, from.id());  // bound, not read
  }
  glBindBufferBase(GL_SHADER_STORAGE_BUFFER, 5, g.scalars.id());
  glDispatchCompute(GLuint((map_.size() + kGroup - 1) / kGroup), 1, 1);
  // The renderer fetches both as texture buffers (and the surface pass as vertex attributes).
  glMemoryBarrier(GL_TEXTURE_FETCH_BARRIER_BIT | GL_VERTEX_ATTRIB_ARRAY_BARRIER_BIT | GL_SHADER_STORAGE_BARRIER_BIT);
  countInverted(g, !mapped_);  // a new count once per state
  mapped_ = true;
  scalarsMapped_ = scalarsMapped_ || scalars;
}

void MappedSimulation::countInverted(Gpu& g, bool request) {
  constexpr std::size_t kInvertedWord = offsetof(sim::gpu::StatusWords, inverted) / sizeof(std::uint32_t);
  if (g.readback->poll()) g.inverted = g.readback->words()[kInvertedWord];  // an earlier frame's count, arrived
  if (!request || g.readback->inFlight()) return;                          // one count in flight at a time
  const GLuint zero = 0;
  glClearNamedBufferData(g.status.id(), GL_R32UI, GL_RED_INTEGER, GL_UNSIGNED_INT, &zero);
  glUseProgram(g.meter.id());
  glProgramUniform1i(g.meter.id(), g.meterTets, GLint(renderTets_.size()));
  glBindTextureUnit(sim::gpu::layout::kUnitPosition, g.positionView.id());
  glBindTextureUnit(sim::gpu::layout::kUnitTetCorners, g.tetView.id());
  glBindBufferBase(GL_SHADER_STORAGE_BUFFER, sim::gpu::layout::kSsboStatus, g.status.id());
  glDispatchCompute(GLuint((renderTets_.size() + sim::gpu::layout::kComputeGroup - 1) / sim::gpu::layout::kComputeGroup), 1, 1);
  glMemoryBarrier(GL_BUFFER_UPDATE_BARRIER_BIT);
  glBindTextureUnit(sim::gpu::layout::kUnitPosition, 0);
  glBindTextureUnit(sim::gpu::layout::kUnitTetCorners, 0);
  glBindBufferBase(GL_SHADER_STORAGE_BUFFER, sim::gpu::layout::kSsboStatus, 0);
  g.readback->request(g.status);
}

const gl::Buffer& MappedSimulation::positionBuffer() {
  if (!mapped_) mapState(false);
  return gpu_->positions;
}

render::ScalarView MappedSimulation::scalarBuffer() {
  if (!scalarsMapped_) mapState(true);
  return {&gpu_->scalars, 1, 0};
}

std::optional<std::size_t> MappedSimulation::invertedTets() const {
  if (!cpu_) return gpu_ ? gpu_->inverted : std::nullopt;  // the newest count that has arrived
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
