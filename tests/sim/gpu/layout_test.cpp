// shaders/common/layout.glsl and src/sim/gpu/layout.h define the same numbers; and the linked
// programs really use them (attribute locations and sampler units queried from GL).
#include "sim/gpu/layout.h"
#include "sim/gpu/substep_clock.h"

#include "gl/shader.h"
#include "gl_fixture.h"
#include "layout_check.h"

#include <map>
#include <string>

namespace layout = mfem::sim::gpu::layout;

TEST(Layout, GlslDefinesMatchTheConstexprs) {
  mfem::test::expectDefines(mfem::gl::shaderDir() / "common/layout.glsl", {
      {"MFEM_LOC_POSITION", layout::kLocPosition},
      {"MFEM_LOC_VELOCITY", layout::kLocVelocity},
      {"MFEM_UNIT_POSITION", layout::kUnitPosition},
      {"MFEM_UNIT_NEIGHBOURS", layout::kUnitNeighbours},
      {"MFEM_UNIT_NEIGHBOUR_OFFSET", layout::kUnitNeighbourOffset},
      {"MFEM_UNIT_REVERSE", layout::kUnitReverse},
      {"MFEM_UNIT_REVERSE_OFFSET", layout::kUnitReverseOffset},
      {"MFEM_UNIT_SELF_VECTOR_VOLUME", layout::kUnitSelfVectorVolume},
      {"MFEM_UNIT_REST_POSITION_MASS", layout::kUnitRestPositionMass},
      {"MFEM_UNIT_SUPPORT_FIXED", layout::kUnitSupportFixed},
      {"MFEM_UNIT_FORCE_MATRIX", layout::kUnitForceMatrix},
      {"MFEM_UNIT_PICK", layout::kUnitPick},
      {"MFEM_UNIT_VELOCITY", layout::kUnitVelocity},
      {"MFEM_UNIT_TET_CORNERS", layout::kUnitTetCorners},
      {"MFEM_UNIT_TET_GRADIENT_VOLUME", layout::kUnitTetGradientVolume},
      {"MFEM_UNIT_POINT_TET_OFFSET", layout::kUnitPointTetOffset},
      {"MFEM_UNIT_POINT_TETS", layout::kUnitPointTets},
      {"MFEM_UNIT_GRADIENT", layout::kUnitGradient},
      {"MFEM_UNIT_TET_DIFFERENCE", layout::kUnitTetDifference},
      {"MFEM_UNIT_TET_FORCE", layout::kUnitTetForce},
      {"MFEM_UNIT_PICK_CARRIER", layout::kUnitPickCarrier},
      {"MFEM_UNIT_PICK_SIMULATION", layout::kUnitPickSimulation},
      {"MFEM_UNIT_STIFFNESS_ROWS", layout::kUnitStiffnessRows},
      {"MFEM_UNIT_TET_PAIR_OFFSET", layout::kUnitTetPairOffset},
      {"MFEM_UNIT_TET_PAIRS", layout::kUnitTetPairs},
      {"MFEM_UNIT_TET_PAIR_DATA", layout::kUnitTetPairData},
      {"MFEM_UNIT_SHELL_OFFSET", layout::kUnitShellOffset},
      {"MFEM_UNIT_SHELL_STENCIL_POINT", layout::kUnitShellStencilPoint},
      {"MFEM_UNIT_SHELL_STENCIL", layout::kUnitShellStencil},
      {"MFEM_UNIT_SHELL_INVERSE", layout::kUnitShellInverse},
      {"MFEM_UNIT_SHELL_PREDICTION", layout::kUnitShellPrediction},
      {"MFEM_UNIT_SHELL_GATHER_OFFSET", layout::kUnitShellGatherOffset},
      {"MFEM_UNIT_SHELL_GATHER", layout::kUnitShellGather},
      {"MFEM_SSBO_PICK", layout::kSsboPick},
      {"MFEM_SSBO_STATUS", layout::kSsboStatus},
      {"MFEM_SSBO_CLOCK", layout::kSsboClock},
      {"MFEM_SSBO_POINT_STIFFENING", layout::kSsboPointStiffening},
      {"MFEM_SSBO_SHELL_PREDICTION", layout::kSsboShellPrediction},
      {"MFEM_STATUS_NONFINITE", layout::kStatusNonFinite},
      {"MFEM_STATUS_TOO_FAST", layout::kStatusTooFast},
      {"MFEM_PICK_NONE", layout::kPickNone},
      {"MFEM_COMPUTE_GROUP", layout::kComputeGroup},
  });
}

class LayoutGl : public mfem::test::GlTest {};

using mfem::test::expectUnits;

TEST_F(LayoutGl, LinkedProgramsUseTheLocationsAndUnits) {
  const mfem::gl::Program force = mfem::gl::buildProgram({{GL_VERTEX_SHADER, "sim/force.vert"}},
                                                         {{"MFEM_DRAG"}, {"MFEM_FIXED"}},
                                                         {"outPosition", "outVelocity"});
  EXPECT_EQ(glGetAttribLocation(force.id(), "position"), layout::kLocPosition);
  EXPECT_EQ(glGetAttribLocation(force.id(), "velocity"), layout::kLocVelocity);
  const std::map<std::string, int> units = {{"forceMatrices", layout::kUnitForceMatrix},
                                            {"reverseNeighbours", layout::kUnitReverse},
                                            {"reverseOffset", layout::kUnitReverseOffset},
                                            {"selfVectorVolume", layout::kUnitSelfVectorVolume},
                                            {"restPositionMass", layout::kUnitRestPositionMass},
                                            {"supportFixed", layout::kUnitSupportFixed},
                                            {"pick", layout::kUnitPick}};
  expectUnits(force, units);
  const mfem::gl::Program centroid =
      mfem::gl::buildProgram({{GL_COMPUTE_SHADER, "sim/drag_centroid.comp"}}, {{"MFEM_KERNEL_NORMAL"}});
  const std::map<std::string, int> centroidUnits = {{"positions", layout::kUnitPosition},
                                                    {"neighbours", layout::kUnitNeighbours},
                                                    {"neighbourOffset", layout::kUnitNeighbourOffset},
                                                    {"restPositionMass", layout::kUnitRestPositionMass},
                                                    {"supportFixed", layout::kUnitSupportFixed}};
  expectUnits(centroid, centroidUnits);
  const mfem::gl::Program strain = mfem::gl::buildProgram({{GL_VERTEX_SHADER, "sim/strain.vert"}}, {},
                                                          {"g0", "g1", "g2"}, GL_INTERLEAVED_ATTRIBS);
  EXPECT_EQ(glGetAttribLocation(strain.id(), "position"), layout::kLocPosition);
  expectUnits(strain, {{"positions", layout::kUnitPosition},
                       {"neighbours", layout::kUnitNeighbours},
                       {"neighbourOffset", layout::kUnitNeighbourOffset},
                       {"restPositionMass", layout::kUnitRestPositionMass},
                       {"selfVectorVolume", layout::kUnitSelfVectorVolume}});
  const mfem::gl::Program stabilizedForce = mfem::gl::buildProgram(
      {{GL_VERTEX_SHADER, "sim/force.vert"}}, {{"MFEM_STABILIZE"}}, {"outPosition", "outVelocity"});
  expectUnits(stabilizedForce, {{"forceMatrices", layout::kUnitForceMatrix}, {"tetForces", layout::kUnitTetForce}});
  const mfem::gl::Program tet = mfem::gl::buildProgram({{GL_VERTEX_SHADER, "sim/tet_difference.vert"}}, {},
                                                       {"vd0", "vd1", "vd2"}, GL_INTERLEAVED_ATTRIBS);
  // TET and STABILIZE read u from STRAIN's (F, u) records, not the positions.
  expectUnits(tet, {{"tetCorners", layout::kUnitTetCorners},
                    {"tetGradientVolume", layout::kUnitTetGradientVolume},
                    {"gradients", layout::kUnitGradient}});
  const mfem::gl::Program stabilize = mfem::gl::buildProgram(
      {{GL_VERTEX_SHADER, "sim/stabilize.vert"}}, {}, {"g0", "g1", "g2", "gl_NextBuffer", "tetForce"},
      GL_INTERLEAVED_ATTRIBS);
  expectUnits(stabilize, {{"forceMatrices", layout::kUnitForceMatrix},
                          {"gradients", layout::kUnitGradient},
                          {"tetPairOffset", layout::kUnitTetPairOffset},
                          {"tetPairs", layout::kUnitTetPairs},
                          {"tetPairData", layout::kUnitTetPairData},
                          {"shellGatherOffset", layout::kUnitShellGatherOffset},
                          {"shellGather", layout::kUnitShellGather},
                          {"shellStencil", layout::kUnitShellStencil},
                          {"shellPredictions", layout::kUnitShellPrediction}});
  const mfem::gl::Program shellFit = mfem::gl::buildProgram({{GL_COMPUTE_SHADER, "sim/shell_fit.comp"}});
  expectUnits(shellFit, {{"gradients", layout::kUnitGradient},
                         {"shellOffset", layout::kUnitShellOffset},
                         {"shellStencilPoint", layout::kUnitShellStencilPoint},
                         {"shellStencil", layout::kUnitShellStencil},
                         {"shellInverse", layout::kUnitShellInverse}});
  const mfem::gl::Program stabilizeEnergy = mfem::gl::buildProgram(
      {{GL_VERTEX_SHADER, "sim/stabilize_energy.vert"}}, {}, {"g0", "g1", "g2", "gl_NextBuffer", "tetForce"},
      GL_INTERLEAVED_ATTRIBS);
  expectUnits(stabilizeEnergy, {{"forceMatrices", layout::kUnitForceMatrix},
                          {"selfVectorVolume", layout::kUnitSelfVectorVolume},
                          {"pointTetOffset", layout::kUnitPointTetOffset},
                          {"pointTets", layout::kUnitPointTets},
                          {"tetGradientVolume", layout::kUnitTetGradientVolume},
                          {"tetDifferences", layout::kUnitTetDifference},
                          {"shellOffset", layout::kUnitShellOffset},
                          {"shellStencilPoint", layout::kUnitShellStencilPoint},
                          {"shellInverse", layout::kUnitShellInverse},
                          {"shellPredictions", layout::kUnitShellPrediction},
                          {"shellGather", layout::kUnitShellGather}});
  const mfem::gl::Program watchdog = mfem::gl::buildProgram({{GL_COMPUTE_SHADER, "sim/watchdog.comp"}});
  expectUnits(watchdog, {{"positions", layout::kUnitPosition},
                         {"velocities", layout::kUnitVelocity},
                         {"neighbours", layout::kUnitNeighbours},
                         {"neighbourOffset", layout::kUnitNeighbourOffset},
                         {"restPositionMass", layout::kUnitRestPositionMass}});
}

TEST_F(LayoutGl, SubstepClockBlockHasTheOffsetsItsCppTwinWrites) {
  // SubstepClock writes the header from C++ (beginFrame), clears the per-point records at
  // kGuardPointOffset and dispatches from kRowsDispatchOffset: the linked std430 block must agree, in
  // every program that declares it (STRAIN and FORCE write it, the rows' gather reads it).
  const mfem::gl::Program rows =
      mfem::gl::buildProgram({{GL_COMPUTE_SHADER, "sim/row_stiffening.comp"}}, {{"MFEM_GUARD_ROWS"}});
  expectUnits(rows, {{"selfVectorVolume", layout::kUnitSelfVectorVolume},
                     {"reverseNeighbours", layout::kUnitReverse},
                     {"reverseOffset", layout::kUnitReverseOffset},
                     {"stiffnessRows", layout::kUnitStiffnessRows}});
  const mfem::gl::Program strain = mfem::gl::buildProgram({{GL_VERTEX_SHADER, "sim/strain.vert"}}, {},
                                                          {"g0", "g1", "g2"}, GL_INTERLEAVED_ATTRIBS);
  const mfem::gl::Program force = mfem::gl::buildProgram({{GL_VERTEX_SHADER, "sim/force.vert"}}, {},
                                                         {"outPosition", "outVelocity"});
  using Clock = mfem::sim::gpu::SubstepClock;
  const std::map<std::string, GLint> offsets = {{"clockStiffeningBits[0]", 0},
                                                {"clockDt[0]", 8},
                                                {"clockElapsed[0]", 16},
                                                {"clockFraction", GLint(Clock::kFractionOffset)},
                                                {"clockRowsBits[0]", 32},
                                                {"clockRowsDispatch[0]", GLint(Clock::kRowsDispatchOffset)},
                                                {"clockGuardPoint[0]", GLint(Clock::kGuardPointOffset)}};
  for (const mfem::gl::Program* p : {&rows, &strain, &force})
    for (const auto& [name, offset] : offsets) {
      const GLuint index = glGetProgramResourceIndex(p->id(), GL_BUFFER_VARIABLE, name.c_str());
      ASSERT_NE(index, GL_INVALID_INDEX) << name;
      const GLenum property = GL_OFFSET;
      GLint value = -1;
      glGetProgramResourceiv(p->id(), GL_BUFFER_VARIABLE, index, 1, &property, 1, nullptr, &value);
      EXPECT_EQ(value, offset) << name;
    }
}
