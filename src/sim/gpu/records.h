#pragma once
// The C++ twins of the simulation's std430 storage blocks, one struct per block, fields by the
// GLSL names. std430 puts a vec3 on a 16-byte boundary and lets a 4-byte scalar fill its last 4
// bytes, so glm::vec3 (12 bytes, 4-aligned) followed by a 4-byte field gives the same offsets; the
// static_asserts pin every offset, and tests/sim/gpu/records_test.cpp checks them against the
// driver's (GL_OFFSET of each buffer variable). Header-only and GL-free: the renderer's grab marker
// and the CPU backend use PickRecord without linking the GPU solver.
#include "sim/gpu/layout.h"

#include <glm/vec3.hpp>

#include <cstddef>
#include <cstdint>

namespace mfem::sim::gpu {

// shaders/common/pick_record.glsl (picker.h): 48 bytes, three RGBA32UI texels. Value-initialised
// it is the cleared record: nothing found, no offset.
struct PickRecord {
  std::uint32_t distanceBits = layout::kPickNone;  // nearest point's distance to the ray, m, float bits
  std::uint32_t index = layout::kPickNone;         // that point p, a read-set index (kPickNone: none)
  float depth = 0.0f;                              // p's ray parameter t at the pick, m
  std::uint32_t found = 0;                         // 1 once a point is picked
  glm::vec3 offset{0.0f};                          // c - x_p at the grab's first centroid dispatch, m
  std::uint32_t offsetSet = 0;                     // 1 once drag_centroid.comp stored offset
  glm::vec3 centre{0.0f};                          // c: p's weighted neighbourhood centroid, world m
  std::uint32_t shown = layout::kPickNone;         // the picked vertex among those searched: p itself, or
                                                   // the rendered vertex p carries (a pick among shown vertices)
};
static_assert(sizeof(PickRecord) == 48 && offsetof(PickRecord, index) == 4 && offsetof(PickRecord, depth) == 8 &&
              offsetof(PickRecord, found) == 12 && offsetof(PickRecord, offset) == 16 &&
              offsetof(PickRecord, offsetSet) == 28 && offsetof(PickRecord, centre) == 32 &&
              offsetof(PickRecord, shown) == 44);
// The first texel (distanceBits .. found): what a continued grab rewrites (Picker::set).
inline constexpr std::size_t kPickHitBytes = offsetof(PickRecord, offset);

// shaders/common/status_block.glsl (watchdog.h): 32 bytes, cleared before each check.
struct StatusWords {
  std::uint32_t status = 0;       // layout::kStatus* bits
  std::uint32_t stretchBits = 0;  // largest principal stretch of any point's F (no unit), float bits
  std::uint32_t inverted = 0;     // render tets with negative deformed volume
  float simulatedFraction = 1.0f;  // of the frame's planned time, copied from the substep clock
  std::uint32_t stiffeningBits = 0;  // the plan's stiffening (core::rowStiffening), float bits
  std::uint32_t padding[3] = {};     // the block's size rounded to 16 bytes, as drivers report it
};
static_assert(sizeof(StatusWords) == 32 && offsetof(StatusWords, stretchBits) == 4 &&
              offsetof(StatusWords, inverted) == 8 && offsetof(StatusWords, simulatedFraction) == 12 &&
              offsetof(StatusWords, stiffeningBits) == 16);

}  // namespace mfem::sim::gpu
