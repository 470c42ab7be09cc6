#include "sim/gpu/passes.h"

#include "gl/shader.h"
#include "sim/core/point_response.h"
#include "sim/gpu/layout.h"

#include <string>

namespace mfem::sim::gpu {
namespace {

gl::Buffer vec4Buffer(std::size_t count, const std::string& label) {
  gl::Buffer b(GLsizeiptr(count * 4 * sizeof(float)), nullptr);
  b.label(label);
  return b;
}

}  // namespace

void runCapture(const gl::Program& program, const gl::VertexArray& vao, const gl::TransformFeedback& tf,
                GLsizei count) {
  glUseProgram(program.id());
  glBindVertexArray(vao.id());
  glBindTransformFeedback(GL_TRANSFORM_FEEDBACK, tf.id());
  glEnable(GL_RASTERIZER_DISCARD);
  glBeginTransformFeedback(GL_POINTS);
  glDrawArrays(GL_POINTS, 0, count);
  glEndTransformFeedback();
  glDisable(GL_RASTERIZER_DISCARD);
  glBindTransformFeedback(GL_TRANSFORM_FEEDBACK, 0);
  glBindVertexArray(0);
}

TextureBuffer makeVec4TextureBuffer(std::size_t count, const std::string& label) {
  TextureBuffer t;
  t.buffer = vec4Buffer(count, label);
  t.view = gl::Texture::bufferView(t.buffer, GL_RGBA32F);
  return t;
}

PointState makePointState(std::size_t count, const char* name) {
  PointState s;
  s.position = vec4Buffer(count, std::string(name) + ".position");
  s.velocity = vec4Buffer(count, std::string(name) + ".velocity");
  s.positionView = gl::Texture::bufferView(s.position, GL_RGBA32F);
  s.velocityView = gl::Texture::bufferView(s.velocity, GL_RGBA32F);
  s.vao = gl::VertexArray::create();
  const GLuint vao = s.vao.id();
  const GLuint buffers[] = {s.position.id(), s.velocity.id()};
  for (int loc : {layout::kLocPosition, layout::kLocVelocity}) {
    glVertexArrayVertexBuffer(vao, GLuint(loc), buffers[loc], 0, 4 * sizeof(float));
    glEnableVertexArrayAttrib(vao, GLuint(loc));
    glVertexArrayAttribFormat(vao, GLuint(loc), 4, GL_FLOAT, GL_FALSE, 0);
    glVertexArrayAttribBinding(vao, GLuint(loc), GLuint(loc));
  }
  s.capture = gl::TransformFeedback::create();
  glTransformFeedbackBufferBase(s.capture.id(), 0, s.position.id());
  glTransformFeedbackBufferBase(s.capture.id(), 1, s.velocity.id());
  return s;
}

ForceMatrices makeForceMatrices(std::size_t count) {
  ForceMatrices g;
  g.storage.buffer = vec4Buffer(3 * count, "forceMatrices");
  g.storage.view = gl::Texture::bufferView(g.storage.buffer, GL_RGBA32F);
  g.capture = gl::TransformFeedback::create();
  glTransformFeedbackBufferBase(g.capture.id(), 0, g.storage.buffer.id());
  return g;
}

std::vector<gl::Define> variantDefines(const Settings& settings, bool anyFixed) {
  std::vector<gl::Define> d;
  switch (settings.kernel) {
    case Kernel::Normal: d.push_back({"MFEM_KERNEL_NORMAL"}); break;
    case Kernel::Spiky: d.push_back({"MFEM_KERNEL_SPIKY"}); break;
    case Kernel::Blobby: d.push_back({"MFEM_KERNEL_BLOBBY"}); break;
  }
  if (anyFixed) d.push_back({"MFEM_FIXED"});
  if (settings.drag) d.push_back({"MFEM_DRAG"});
  if (settings.floor) d.push_back({"MFEM_FLOOR"});
  if (settings.sphere) d.push_back({"MFEM_SPHERE"});
  if (settings.material.stabilization > 0.0) d.push_back({"MFEM_STABILIZE"});
  return d;
}

namespace {

gl::Program buildStrainProgram(bool stabilized, MaterialModel model, bool shellFit) {
  std::vector<gl::Define> defines{{"MFEM_MATERIAL_MODEL", std::to_string(glslId(model))}};
  if (!stabilized)
    return gl::buildProgram({{GL_VERTEX_SHADER, "sim/strain.vert"}}, defines, {"g0", "g1", "g2"}, GL_INTERLEAVED_ATTRIBS);
  defines.push_back({"MFEM_STABILIZE"});
  if (shellFit) defines.push_back({"MFEM_SHELL_FIT_IN_STRAIN"});
  return gl::buildProgram({{GL_VERTEX_SHADER, "sim/strain.vert"}}, defines,
                          {"g0", "g1", "g2", "gl_NextBuffer", "gradient0", "gradient1", "gradient2"},
                          GL_INTERLEAVED_ATTRIBS);
}

}  // namespace

StrainPass::StrainPass(bool stabilized, MaterialModel model, bool shellFit)
    : stabilized_(stabilized),
      model_(model),
      shellFit_(stabilized && shellFit),
      program_(buildStrainProgram(stabilized, model, shellFit_)),
      lambda_(program_.uniform("lambda")),
      mu_(program_.uniform("mu")),
      kv_(program_.uniform("kv")),
      clocked_(program_.uniform("clocked")),
      clockSlot_(program_.uniform("clockSlot")),
      clockUniforms_(SubstepClock::StrainUniforms::of(program_)) {}

void StrainPass::run(const PointState& read, const StaticData& data, const gl::TransformFeedback& capture,
                     GLsizei count, const Material& material, const SubstepClock* clock) const {
  glProgramUniform1f(program_.id(), lambda_, float(lameLambda(material)));
  glProgramUniform1i(program_.id(), clocked_, clock ? 1 : 0);
  if (clock) {
    glProgramUniform1i(program_.id(), clockSlot_, clock->slot());
    glBindBufferBase(GL_SHADER_STORAGE_BUFFER, layout::kSsboClock, clock->buffer().id());
  }
  glProgramUniform1f(program_.id(), mu_, float(lameMu(material)));
  glProgramUniform1f(program_.id(), kv_, float(material.kv));
  glBindTextureUnit(layout::kUnitPosition, read.positionView.id());
  glBindTextureUnit(layout::kUnitNeighbours, data.neighbours.view.id());
  glBindTextureUnit(layout::kUnitNeighbourOffset, data.neighbourOffset.view.id());
  glBindTextureUnit(layout::kUnitSelfVectorVolume, data.selfVectorVolume.view.id());
  glBindTextureUnit(layout::kUnitRestPositionMass, data.restPositionMass.view.id());
  glBindTextureUnit(layout::kUnitStiffnessRows, data.stiffnessRows.view.id());
  glBindTextureUnit(layout::kUnitForceMatrix, 0);  // G is being captured: keep it off every unit
  glBindTextureUnit(layout::kUnitGradient, 0);     // so is F, when stabilised
  runCapture(program_, read.vao, capture, count);
  if (clock) glBindBufferBase(GL_SHADER_STORAGE_BUFFER, layout::kSsboClock, 0);
}

ForcePass::ForcePass(const Settings& settings, bool anyFixed)
    : program_(gl::buildProgram({{GL_VERTEX_SHADER, "sim/force.vert"}}, variantDefines(settings, anyFixed),
                                {"outPosition", "outVelocity"}, GL_SEPARATE_ATTRIBS)),
      dt_(program_.uniform("dt")),
      clocked_(program_.uniform("clocked")),
      gravity_(program_.uniform("gravity")),
      damping_(program_.uniform("damping")),
      dragActive_(program_.uniform("dragActive")),
      dragOrigin_(program_.uniform("dragOrigin")),
      dragDirection_(program_.uniform("dragDirection")),
      dragStiffness_(program_.uniform("dragStiffness")),
      floorY_(program_.uniform("floorY")),
      floorFriction_(program_.uniform("floorFriction")),
      sphereCenter_(program_.uniform("sphereCenter")),
      sphereRadius_(program_.uniform("sphereRadius")),
      clockUniforms_(SubstepClock::RuleUniforms::of(program_)) {
  if (settings.drag)
    centroid_ = gl::buildProgram({{GL_COMPUTE_SHADER, "sim/drag_centroid.comp"}}, variantDefines(settings, anyFixed));
}

void ForcePass::updateDragCentroid(const PointState& read, const StaticData& data, const DragInput& drag) const {
  glUseProgram(centroid_.id());
  glBindTextureUnit(layout::kUnitPosition, read.positionView.id());
  glBindTextureUnit(layout::kUnitNeighbours, data.neighbours.view.id());
  glBindTextureUnit(layout::kUnitNeighbourOffset, data.neighbourOffset.view.id());
  glBindTextureUnit(layout::kUnitRestPositionMass, data.restPositionMass.view.id());
  glBindTextureUnit(layout::kUnitSupportFixed, data.supportFixed.view.id());
  glBindTextureUnit(layout::kUnitPick, 0);  // written below as a storage buffer
  glBindBufferBase(GL_SHADER_STORAGE_BUFFER, layout::kSsboPick, drag.record->id());
  glDispatchCompute(1, 1, 1);
  glMemoryBarrier(GL_TEXTURE_FETCH_BARRIER_BIT | GL_SHADER_STORAGE_BARRIER_BIT);
  glBindBufferBase(GL_SHADER_STORAGE_BUFFER, layout::kSsboPick, 0);
}

void ForcePass::setUniforms(const DragInput& drag, double dt, const Settings& s) const {
  const GLuint p = program_.id();
  glProgramUniform1f(p, dt_, float(dt));
  const glm::vec3 g(s.gravity);
  glProgramUniform3f(p, gravity_, g.x, g.y, g.z);
  glProgramUniform1f(p, damping_, float(s.material.damping));
  // Locations of uniforms the variant compiled out are -1, which glProgramUniform ignores.
  glProgramUniform1i(p, dragActive_, drag.active ? 1 : 0);
  glProgramUniform3f(p, dragOrigin_, drag.origin.x, drag.origin.y, drag.origin.z);
  glProgramUniform3f(p, dragDirection_, drag.direction.x, drag.direction.y, drag.direction.z);
  glProgramUniform1f(p, dragStiffness_, float(s.dragStiffness));
  if (s.floor) {
    glProgramUniform1f(p, floorY_, float(s.floor->y));
    glProgramUniform1f(p, floorFriction_, float(s.floor->friction));
  }
  if (s.sphere) {
    const glm::vec3 c(s.sphere->center);
    glProgramUniform3f(p, sphereCenter_, c.x, c.y, c.z);
    glProgramUniform1f(p, sphereRadius_, float(s.sphere->radius));
  }
}

void ForcePass::run(const PointState& read, const PointState& write, const StaticData& data, const ForceMatrices& G,
                    const gl::Texture* tetForce, const DragInput& drag, GLsizei count, double dt,
                    const Settings& settings, const SubstepClock* clock) const {
  if (drag.active && centroid_) updateDragCentroid(read, data, drag);
  setUniforms(drag, dt, settings);
  glProgramUniform1i(program_.id(), clocked_, clock ? 1 : 0);
  if (clock) {
    glProgramUniform1i(program_.id(), clockUniforms_.slot, clock->slot());
    glBindBufferBase(GL_SHADER_STORAGE_BUFFER, layout::kSsboClock, clock->buffer().id());
  }
  glBindTextureUnit(layout::kUnitForceMatrix, G.storage.view.id());
  glBindTextureUnit(layout::kUnitReverse, data.reverse.view.id());
  glBindTextureUnit(layout::kUnitReverseOffset, data.reverseOffset.view.id());
  glBindTextureUnit(layout::kUnitSelfVectorVolume, data.selfVectorVolume.view.id());
  glBindTextureUnit(layout::kUnitRestPositionMass, data.restPositionMass.view.id());
  glBindTextureUnit(layout::kUnitSupportFixed, data.supportFixed.view.id());
  glBindTextureUnit(layout::kUnitPick, drag.pick ? drag.pick->id() : 0);
  glBindTextureUnit(layout::kUnitVelocity, 0);
  glBindTextureUnit(layout::kUnitTetForce, tetForce ? tetForce->id() : 0);
  runCapture(program_, read.vao, write.capture, count);
  if (clock) glBindBufferBase(GL_SHADER_STORAGE_BUFFER, layout::kSsboClock, 0);
}

}  // namespace mfem::sim::gpu
