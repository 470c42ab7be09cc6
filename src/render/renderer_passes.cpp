// The per-frame pass list of Renderer: keys -> sort -> project and integrate (or an inspection
// mode). Each pass sets all the GL state it relies on.
#include "render/renderer.h"

#include "render/renderer_gpu.h"

#include <algorithm>
#include <bit>
#include <chrono>
#include <ctime>
#include <stdexcept>
#include <string>

namespace mfem::render {

namespace {

// With stage sync on, waits for the GPU and returns the milliseconds since `since` (then resets it).
double syncedLap(bool on, std::chrono::steady_clock::time_point& since) {
  if (!on) return 0.0;
  glFinish();
  const auto now = std::chrono::steady_clock::now();
  const double ms = std::chrono::duration<double, std::milli>(now - since).count();
  since = now;
  return ms;
}

// Re-attached every frame (cheap): a buffer name that GL freed and reused would otherwise leave the
// view on the deleted buffer.
void attachView(const gl::Texture& view, const gl::Buffer& buffer, GLenum format) {
  glTextureBuffer(view.id(), format, buffer.id());
}

struct ScalarChoice {
  const gl::Texture* view;
  glm::vec2 range;       // normalisation (min, 1 / (max - min))
  glm::ivec2 layout{1, 0};  // (stride, offset) in texels of the view
};

// The scalar texture to use, its normalisation and layout.
ScalarChoice chooseScalar(Renderer::Gpu& gpu, const Renderer& r, const ScalarView* simulation, const RenderSettings& s) {
  auto normaliser = [](glm::vec2 range) {
    const float span = range.y - range.x;
    return glm::vec2(range.x, span != 0.0f ? 1.0f / span : 0.0f);
  };
  const bool dataset = r.hasDatasetScalar() &&
                       (s.scalar == ScalarSource::Auto || s.scalar == ScalarSource::Dataset ||
                        (s.scalar == ScalarSource::Simulation && !simulation));
  const bool sim = simulation && !dataset && s.scalar != ScalarSource::Distance;
  if (dataset) return {&gpu.datasetView, normaliser(r.datasetRange())};
  if (sim) return {&gpu.simulationView, normaliser(s.simulationRange), {simulation->stride, simulation->offset}};
  return {&gpu.distanceView, glm::vec2(0.0f, 1.0f)};
}

void checkScalarView(const ScalarView& v, std::size_t vertices) {
  if (!v.buffer) throw std::invalid_argument("Renderer::draw: simulation scalar view without a buffer");
  if (v.stride < 1 || v.offset < 0 || v.offset >= v.stride)
    throw std::invalid_argument("Renderer::draw: simulation scalar view needs stride >= 1 and 0 <= offset < stride, got " +
                                std::to_string(v.stride) + ", " + std::to_string(v.offset));
  const std::size_t floats = (vertices - 1) * std::size_t(v.stride) + std::size_t(v.offset) + 1;
  if (std::size_t(v.buffer->size()) < floats * sizeof(float))
    throw std::invalid_argument("Renderer::draw: simulation scalar buffer holds fewer than (#V - 1) * stride + offset + 1 = " +
                                std::to_string(floats) + " floats");
}

// hapt.frag's map from gl_FragCoord.xy to the eye ray's (x, y) / -z: with w = -z,
// ndc.x = -(P00 x + P20 z) / z, so x / -z = (ndc.x + P20) / P00, ndc.x = 2 fragCoord.x / width - 1.
// Orthographic: 0 (every ray runs along -z).
glm::vec4 rayFromPixel(const Camera& camera) {
  if (!camera.perspective) return glm::vec4(0.0f);
  const glm::mat4& p = camera.projection;
  const glm::vec2 scale(p[0][0], p[1][1]), shift(p[2][0], p[2][1]);
  return {2.0f / (float(camera.viewport.x) * scale.x), 2.0f / (float(camera.viewport.y) * scale.y),
          (shift.x - 1.0f) / scale.x, (shift.y - 1.0f) / scale.y};
}

}  // namespace

void Renderer::bindInputs(const gl::Buffer& positions, const ScalarView* simulation, const RenderSettings& settings) {
  Gpu& gpu = *gpu_;
  attachView(gpu.positionView, positions, GL_RGBA32F);
  if (simulation) attachView(gpu.simulationView, *simulation->buffer, GL_R32F);
  const ScalarChoice scalar = chooseScalar(gpu, *this, simulation, settings);
  const bool autoRange = settings.autoRange && scalar.view == &gpu.simulationView;
  glBindTextureUnit(unit::kPosition, gpu.positionView.id());
  glBindTextureUnit(unit::kScalar, scalar.view->id());
  glBindTextureUnit(unit::kTets, gpu.tetsView.id());
  uploadTransfer(gpu, settings.transfer);
  glBindTextureUnit(unit::kTransfer, gpu.transfer.id());
  glBindTextureUnit(unit::kHaptTable, gpu.haptTable.id());
  glBindTextureUnit(unit::kDistance, gpu.distanceView.id());
  for (ProgramWithCamera* p : {&gpu.range, &gpu.volume[0], &gpu.volume[1], &gpu.litVolume[0], &gpu.litVolume[1],
                               &gpu.fill, &gpu.surface, &gpu.overlay, &gpu.wireframe, &gpu.points}) {
    glProgramUniform2f(p->program.id(), p->scalarRange, scalar.range.x, scalar.range.y);
    glProgramUniform2i(p->program.id(), p->scalarLayout, scalar.layout.x, scalar.layout.y);
    glProgramUniform1i(p->program.id(), p->autoRange, autoRange ? 1 : 0);
  }
  glBindBufferBase(GL_UNIFORM_BUFFER, kRangeUniformBlock, gpu.rangeBits.id());
  const glm::uvec3 source(simulation ? simulation->buffer->id() : 0u, scalar.layout.x, scalar.layout.y);
  if (source != gpu.currentRangeSource) shownRange_.reset();  // another scalar: its own range, when it arrives
  gpu.currentRangeSource = source;
  if (autoRange) reduceRange();
  else shownRange_.reset();
}

void Renderer::drawFrame(const Camera& camera, const gl::Buffer& positions, const ScalarView* simulation,
                         const RenderSettings& settings) {
  if (positions.size() < GLsizeiptr(vertexCount_ * 16))
    throw std::invalid_argument("Renderer::draw: position buffer smaller than #V vec4");
  if (simulation) checkScalarView(*simulation, vertexCount_);
  collectTimings();
  collectRange();
  bindInputs(positions, simulation, settings);
  Gpu& gpu = *gpu_;
  glViewport(0, 0, camera.viewport.x, camera.viewport.y);
  if (settings.clear) {
    glDepthMask(GL_TRUE);
    glClearColor(settings.background.r, settings.background.g, settings.background.b, settings.background.a);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
  }
  TimerSlot& slot = gpu.timers[gpu.frame++ % gpu.timers.size()];
  const bool timed = !slot.pending;
  const bool volume = settings.mode == Mode::Volume || settings.mode == Mode::FillOnly ||
                      settings.mode == Mode::VolumeSurface;
  auto lap = std::chrono::steady_clock::now();
  syncedLap(stageSync_, lap);
  if (volume) {
    if (timed) glBeginQuery(GL_TIME_ELAPSED, slot.keys.id());
    computeKeys(camera);
    if (timed) glEndQuery(GL_TIME_ELAPSED);
    timings_.wallKeysMs = syncedLap(stageSync_, lap);
    if (timed) glBeginQuery(GL_TIME_ELAPSED, slot.sort.id());
    sorter_.sort();
    if (timed) glEndQuery(GL_TIME_ELAPSED);
    timings_.wallSortMs = syncedLap(stageSync_, lap);
  }
  const std::clock_t cpuStart = std::clock();
  if (timed) glBeginQuery(GL_TIME_ELAPSED, slot.draw.id());
  if (volume) drawTetrahedra(camera, settings);
  else drawInspection(camera, settings);
  if (settings.mode == Mode::VolumeSurface) drawSurfaceOverlay(camera, settings);
  if (timed) glEndQuery(GL_TIME_ELAPSED);
  timings_.wallDrawMs = syncedLap(stageSync_, lap);
  if (stageSync_) timings_.cpuDrawMs = 1e3 * double(std::clock() - cpuStart) / CLOCKS_PER_SEC;
  if (timed) slot.pending = true, slot.volume = volume, slot.frame = gpu.frame;
}

void Renderer::reduceRange() {
  Gpu& gpu = *gpu_;
  const GLuint empty[2] = {0xffffffffu, 0u};  // min identity, max identity (ordered bits); stays on the GPU
  glClearNamedBufferSubData(gpu.rangeBits.id(), GL_RG32UI, 0, 8, GL_RG_INTEGER, GL_UNSIGNED_INT, empty);
  glUseProgram(gpu.range.program.id());
  glProgramUniform1ui(gpu.range.program.id(), gpu.range.count, GLuint(vertexCount_));
  glBindBufferBase(GL_SHADER_STORAGE_BUFFER, kRangeBinding, gpu.rangeBits.id());
  glDispatchCompute(GLuint((vertexCount_ + 255) / 256), 1, 1);
  glMemoryBarrier(GL_UNIFORM_BARRIER_BIT | GL_BUFFER_UPDATE_BARRIER_BIT);
  if (gpu.rangeReadback.request(gpu.rangeBits)) gpu.rangeSource = gpu.currentRangeSource;
}

// The legend's range: the newest reduction that has arrived (never waits).
void Renderer::collectRange() {
  Gpu& gpu = *gpu_;
  if (!gpu.rangeReadback.poll()) return;
  if (gpu.rangeSource != gpu.currentRangeSource) return;  // measured on a scalar no longer shown
  const std::uint32_t* w = gpu.rangeReadback.words();
  auto fromOrdered = [](std::uint32_t b) {
    return std::bit_cast<float>((b & 0x80000000u) != 0u ? b & 0x7fffffffu : ~b);
  };
  if (w[0] > w[1]) shownRange_.reset();
  else shownRange_ = glm::vec2(std::min(0.0f, fromOrdered(w[0])), fromOrdered(w[1]));
}

void Renderer::computeKeys(const Camera& camera) {
  Gpu& gpu = *gpu_;
  glUseProgram(gpu.keys.program.id());
  glProgramUniformMatrix4fv(gpu.keys.program.id(), gpu.keys.view, 1, GL_FALSE, &camera.view[0][0]);
  glProgramUniform1ui(gpu.keys.program.id(), gpu.keys.tetCount, GLuint(tetCount_));
  glProgramUniform1i(gpu.keys.program.id(), gpu.keys.perspective, camera.perspective ? 1 : 0);
  glBindBufferBase(GL_SHADER_STORAGE_BUFFER, kKeysBinding, sorter_.keys().id());
  glDispatchCompute(GLuint((tetCount_ + 255) / 256), 1, 1);
  glMemoryBarrier(GL_SHADER_STORAGE_BARRIER_BIT);
}

void Renderer::drawTetrahedra(const Camera& camera, const RenderSettings& settings) {
  Gpu& gpu = *gpu_;
  const Lighting& light = settings.lighting;
  const ProgramWithCamera& p = settings.mode == Mode::FillOnly ? gpu.fill
                               : light.enabled              ? gpu.litVolume[camera.perspective]
                                                            : gpu.volume[camera.perspective];
  glUseProgram(p.program.id());
  if (light.enabled) {
    glProgramUniform4f(p.program.id(), p.lighting, light.ambient, light.diffuse, light.specular, light.shininess);
    glProgramUniform1f(p.program.id(), p.flatSpan, light.flatSpan);
  }
  glProgramUniformMatrix4fv(p.program.id(), p.view, 1, GL_FALSE, &camera.view[0][0]);
  glProgramUniformMatrix4fv(p.program.id(), p.projection, 1, GL_FALSE, &camera.projection[0][0]);
  glProgramUniform1f(p.program.id(), p.opacityScale, settings.opacityScale);
  const glm::vec4 ray = rayFromPixel(camera);
  glProgramUniform4fv(p.program.id(), p.rayFromPixel, 1, &ray[0]);
  glDisable(GL_DEPTH_TEST);
  glDepthMask(GL_FALSE);
  glDisable(GL_CULL_FACE);
  glEnable(GL_BLEND);
  glBlendEquation(GL_FUNC_ADD);
  glBlendFunc(GL_ONE, GL_ONE_MINUS_SRC_ALPHA);
  glBindVertexArray(gpu.orderVao.id());
  glDrawArrays(GL_POINTS, 0, GLsizei(tetCount_));
  glBindVertexArray(0);  // the order buffer stays out of vertex state while the next sort writes it
  glDisable(GL_BLEND);
  glDepthMask(GL_TRUE);
}

void Renderer::drawInspection(const Camera& camera, const RenderSettings& settings) {
  Gpu& gpu = *gpu_;
  const ProgramWithCamera& p = settings.mode == Mode::Surface  ? gpu.surface
                               : settings.mode == Mode::Points ? gpu.points
                                                               : gpu.wireframe;
  glUseProgram(p.program.id());
  glProgramUniformMatrix4fv(p.program.id(), p.view, 1, GL_FALSE, &camera.view[0][0]);
  glProgramUniformMatrix4fv(p.program.id(), p.projection, 1, GL_FALSE, &camera.projection[0][0]);
  glProgramUniform4fv(p.program.id(), p.colour, 1, &settings.lineColour[0]);
  glProgramUniform1f(p.program.id(), p.pointSize, settings.pointSize);
  glDisable(GL_BLEND);
  glDisable(GL_CULL_FACE);
  glDepthMask(GL_TRUE);
  if (settings.mode == Mode::Surface) {
    glEnable(GL_DEPTH_TEST);
    glDepthFunc(GL_LESS);
    glBindVertexArray(gpu.facesVao.id());
    glDrawElements(GL_TRIANGLES, gpu.faceIndexCount, GL_UNSIGNED_INT, nullptr);
    glDisable(GL_DEPTH_TEST);
  } else if (settings.mode == Mode::Wireframe) {
    glDisable(GL_DEPTH_TEST);
    glEnable(GL_BLEND);  // translucent lines show the edge density of dense meshes
    glBlendFunc(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA);
    glBindVertexArray(gpu.edgesVao.id());
    glDrawElements(GL_LINES, gpu.edgeIndexCount, GL_UNSIGNED_INT, nullptr);
    glDisable(GL_BLEND);
  } else {
    glDisable(GL_DEPTH_TEST);
    glEnable(GL_PROGRAM_POINT_SIZE);
    glBindVertexArray(gpu.emptyVao.id());
    glDrawArrays(GL_POINTS, 0, GLsizei(vertexCount_));
      glDisable(GL_PROGRAM_POINT_SIZE);
  }
  glBindVertexArray(0);
}

// Mode::VolumeSurface after the volume (renderer.h): depth of the faces, then their nearest layer
// blended over the volume.
void Renderer::drawSurfaceOverlay(const Camera& camera, const RenderSettings& settings) {
  Gpu& gpu = *gpu_;
  const ProgramWithCamera& p = gpu.overlay;
  glUseProgram(p.program.id());
  glProgramUniformMatrix4fv(p.program.id(), p.view, 1, GL_FALSE, &camera.view[0][0]);
  glProgramUniformMatrix4fv(p.program.id(), p.projection, 1, GL_FALSE, &camera.projection[0][0]);
  glProgramUniform4fv(p.program.id(), p.colour, 1, &settings.overlayColour[0]);
  glDisable(GL_CULL_FACE);
  glDisable(GL_BLEND);
  glEnable(GL_DEPTH_TEST);
  glBindVertexArray(gpu.facesVao.id());
  glDepthMask(GL_TRUE);
  glDepthFunc(GL_LESS);
  glColorMask(GL_FALSE, GL_FALSE, GL_FALSE, GL_FALSE);
  glDrawElements(GL_TRIANGLES, gpu.faceIndexCount, GL_UNSIGNED_INT, nullptr);
  glColorMask(GL_TRUE, GL_TRUE, GL_TRUE, GL_TRUE);
  glDepthMask(GL_FALSE);
  glDepthFunc(GL_LEQUAL);  // same program and vertices: the nearest layer passes, the ones behind fail
  glEnable(GL_BLEND);
  glBlendEquation(GL_FUNC_ADD);
  glBlendFunc(GL_ONE, GL_ONE_MINUS_SRC_ALPHA);
  glDrawElements(GL_TRIANGLES, gpu.faceIndexCount, GL_UNSIGNED_INT, nullptr);
  glDisable(GL_BLEND);
  glDepthMask(GL_TRUE);
  glDepthFunc(GL_LESS);
  glDisable(GL_DEPTH_TEST);
  glBindVertexArray(0);
}

void Renderer::collectTimings() {
  std::size_t newest = 0;
  for (TimerSlot& slot : gpu_->timers) {
    if (!slot.pending || !slot.draw.available()) continue;
    slot.pending = false;
    if (slot.frame < newest) continue;
    newest = slot.frame;
    const double toMs = 1e-6;
    timings_.keysMs = slot.volume ? double(slot.keys.result()) * toMs : 0.0;
    timings_.sortMs = slot.volume ? double(slot.sort.result()) * toMs : 0.0;
    timings_.drawMs = double(slot.draw.result()) * toMs;
    timings_.valid = true;
  }
}

}  // namespace mfem::render
