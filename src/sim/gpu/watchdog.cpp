#include "sim/gpu/watchdog.h"

#include "gl/shader.h"
#include "sim/gpu/layout.h"
#include "sim/gpu/records.h"
#include "sim/gpu/substep_clock.h"

#include <algorithm>
#include <bit>
#include <cstring>
#include <type_traits>
#include <utility>

namespace mfem::sim::gpu {
namespace {

constexpr std::size_t kStatusWords = sizeof(StatusWords) / sizeof(std::uint32_t);

gl::Buffer snapshotBuffer(std::size_t count, const char* label) {
  gl::Buffer b(GLsizeiptr(count * 4 * sizeof(float)), nullptr, 0);
  b.label(label);
  return b;
}

void copyBuffer(const gl::Buffer& from, const gl::Buffer& to) {
  glCopyNamedBufferSubData(from.id(), to.id(), 0, 0, from.size());
}

}  // namespace

std::string describeStatus(std::uint32_t status, float speedLimit) {
  return describeRunaway((status & layout::kStatusNonFinite) != 0, (status & layout::kStatusTooFast) != 0, speedLimit);
}

Watchdog::Watchdog(std::size_t count, std::size_t tets, float speedLimit)
    : count_(count),
      speedLimit_(speedLimit),
      tets_(tets),
      program_(gl::buildProgram({{GL_COMPUTE_SHADER, "sim/watchdog.comp"}})),
      inverted_(gl::buildProgram({{GL_COMPUTE_SHADER, "sim/inverted.comp"}})),
      rows_(gl::buildProgram({{GL_COMPUTE_SHADER, "sim/row_stiffening.comp"}})),
      countLocation_(program_.uniform("count")),
      speedLimitLocation_(program_.uniform("speedLimit")),
      tetCountLocation_(inverted_.uniform("tetCount")),
      rowCountLocation_(rows_.uniform("count")),
      lambdaLocation_(program_.uniform("lambda")),
      muLocation_(program_.uniform("mu")),
      kvLocation_(program_.uniform("kv")),
      modelLocation_(program_.uniform("model")),
      status_(sizeof(StatusWords), nullptr),
      pointStiffening_(GLsizeiptr(std::max<std::size_t>(count, 1) * sizeof(float)), nullptr, 0),
      readback_(kStatusWords, "watchdog.staging"),
      candidatePosition_(snapshotBuffer(count, "snapshot.candidate.position")),
      candidateVelocity_(snapshotBuffer(count, "snapshot.candidate.velocity")),
      goodPosition_(snapshotBuffer(count, "snapshot.good.position")),
      goodVelocity_(snapshotBuffer(count, "snapshot.good.velocity")) {
  status_.label("watchdog.status");
  pointStiffening_.label("watchdog.pointStiffening");
}

bool Watchdog::check(const PointState& state, const StaticData& data, const gl::Buffer* clock) {
  if (readback_.inFlight()) return false;
  const std::uint32_t zero = 0;
  glClearNamedBufferData(status_.id(), GL_R32UI, GL_RED_INTEGER, GL_UNSIGNED_INT, &zero);
  glProgramUniform1i(program_.id(), countLocation_, GLint(count_));
  glProgramUniform1f(program_.id(), speedLimitLocation_, speedLimit_);
  glProgramUniform1f(program_.id(), lambdaLocation_, float(material_.lambda));
  glProgramUniform1f(program_.id(), muLocation_, float(material_.mu));
  glProgramUniform1f(program_.id(), kvLocation_, float(material_.kv));
  glProgramUniform1i(program_.id(), modelLocation_, material_.modelId);
  glUseProgram(program_.id());
  glBindTextureUnit(layout::kUnitPosition, state.positionView.id());
  glBindTextureUnit(layout::kUnitVelocity, state.velocityView.id());
  glBindTextureUnit(layout::kUnitNeighbours, data.neighbours.view.id());
  glBindTextureUnit(layout::kUnitNeighbourOffset, data.neighbourOffset.view.id());
  glBindTextureUnit(layout::kUnitRestPositionMass, data.restPositionMass.view.id());
  glBindBufferBase(GL_SHADER_STORAGE_BUFFER, layout::kSsboStatus, status_.id());
  glBindBufferBase(GL_SHADER_STORAGE_BUFFER, layout::kSsboPointStiffening, pointStiffening_.id());
  const GLuint groups = GLuint((count_ + layout::kComputeGroup - 1) / layout::kComputeGroup);
  glDispatchCompute(groups, 1, 1);
  glMemoryBarrier(GL_SHADER_STORAGE_BARRIER_BIT);  // every point's stiffening before the gather
  glProgramUniform1i(rows_.id(), rowCountLocation_, GLint(count_));
  glUseProgram(rows_.id());
  glBindTextureUnit(layout::kUnitSelfVectorVolume, data.selfVectorVolume.view.id());
  glBindTextureUnit(layout::kUnitReverse, data.reverse.view.id());
  glBindTextureUnit(layout::kUnitReverseOffset, data.reverseOffset.view.id());
  glBindTextureUnit(layout::kUnitStiffnessRows, data.stiffnessRows.view.id());
  glDispatchCompute(groups, 1, 1);
  glBindBufferBase(GL_SHADER_STORAGE_BUFFER, layout::kSsboPointStiffening, 0);
  if (tets_ > 0) {
    glProgramUniform1i(inverted_.id(), tetCountLocation_, GLint(tets_));
    glUseProgram(inverted_.id());
    glBindTextureUnit(layout::kUnitTetCorners, data.tetCorners.view.id());
    glDispatchCompute(GLuint((tets_ + layout::kComputeGroup - 1) / layout::kComputeGroup), 1, 1);
    glBindTextureUnit(layout::kUnitTetCorners, 0);
  }
  glMemoryBarrier(GL_BUFFER_UPDATE_BARRIER_BIT);  // also orders the clock's writes before its copy
  glBindBufferBase(GL_SHADER_STORAGE_BUFFER, layout::kSsboStatus, 0);
  constexpr GLintptr kFractionOffset = offsetof(StatusWords, simulatedFraction);
  if (clock) {
    glCopyNamedBufferSubData(clock->id(), status_.id(), SubstepClock::kFractionOffset, kFractionOffset, sizeof(float));
  } else {
    const float whole = 1.0f;
    glNamedBufferSubData(status_.id(), kFractionOffset, sizeof(float), &whole);
  }
  glBindTextureUnit(layout::kUnitVelocity, 0);
  candidateInFlight_ = policy_.beginCheck();
  if (candidateInFlight_) {  // before the readback's fence, which then covers these copies too
    copyBuffer(state.position, candidatePosition_);
    copyBuffer(state.velocity, candidateVelocity_);
  }
  readback_.request(status_);
  return true;
}

bool Watchdog::poll(const PointState& state, const gl::Buffer& rest, bool wait) {
  if (!readback_.poll(wait)) return false;
  StatusWords words;
  static_assert(std::is_trivially_copyable_v<StatusWords>);
  std::memcpy(static_cast<void*>(&words), readback_.words(), sizeof(words));
  if (words.status == 0) {
    measuredStretch_ = std::max(1.0f, std::bit_cast<float>(words.stretchBits));
    measuredStiffening_ = std::max(1.0f, std::bit_cast<float>(words.stiffeningBits));
    invertedTets_ = words.inverted;
    simulatedFraction_ = words.simulatedFraction;
    ++cleanChecks_;
    if (candidateInFlight_) {
      std::swap(candidatePosition_, goodPosition_);
      std::swap(candidateVelocity_, goodVelocity_);
    }
    policy_.clean(candidateInFlight_);
    return false;
  }
  lastCause_ = describeStatus(words.status, speedLimit_);
  measuredStretch_ = 1.0f;  // of the restored state: unknown until its check
  measuredStiffening_ = 1.0f;
  simulatedFraction_ = 1.0f;
  invertedTets_.reset();
  restore(state, rest, policy_.flagged());
  return true;
}

void Watchdog::restore(const PointState& state, const gl::Buffer& rest, WatchdogPolicy::Restore what) const {
  if (what == WatchdogPolicy::Restore::Snapshot) {
    copyBuffer(goodPosition_, state.position);
    copyBuffer(goodVelocity_, state.velocity);
    return;
  }
  copyBuffer(rest, state.position);
  const float zero[4] = {0, 0, 0, 0};
  glClearNamedBufferData(state.velocity.id(), GL_RGBA32F, GL_RGBA, GL_FLOAT, zero);
}

std::size_t Watchdog::bytes() const {
  std::size_t b = 0;
  for (const gl::Buffer* buffer : {&status_, &pointStiffening_, &candidatePosition_, &candidateVelocity_, &goodPosition_, &goodVelocity_})
    b += std::size_t(buffer->size());
  b += readback_.bytes();
  return b;
}

void Watchdog::forget() {
  readback_.forget();
  candidateInFlight_ = false;
  measuredStretch_ = 1.0f;
  measuredStiffening_ = 1.0f;
  simulatedFraction_ = 1.0f;
  invertedTets_.reset();
  policy_.forget();
}

}  // namespace mfem::sim::gpu
