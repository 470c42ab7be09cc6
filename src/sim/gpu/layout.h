#pragma once
// The C++ side of shaders/common/layout.glsl: attribute locations, texture units, storage-buffer
// bindings and status bits of the simulation passes. tests/sim/gpu/layout_test.cpp checks that
// every constant here equals the #define of the same name in the GLSL file.
#include <cstdint>

namespace mfem::sim::gpu::layout {

inline constexpr int kLocPosition = 0;  // MFEM_LOC_POSITION
inline constexpr int kLocVelocity = 1;  // MFEM_LOC_VELOCITY

inline constexpr int kUnitPosition = 0;         // MFEM_UNIT_POSITION
inline constexpr int kUnitNeighbours = 1;       // MFEM_UNIT_NEIGHBOURS
inline constexpr int kUnitNeighbourOffset = 2;  // MFEM_UNIT_NEIGHBOUR_OFFSET
inline constexpr int kUnitReverse = 3;          // MFEM_UNIT_REVERSE
inline constexpr int kUnitReverseOffset = 4;    // MFEM_UNIT_REVERSE_OFFSET
inline constexpr int kUnitSelfVectorVolume = 5;  // MFEM_UNIT_SELF_VECTOR_VOLUME
inline constexpr int kUnitRestPositionMass = 6;  // MFEM_UNIT_REST_POSITION_MASS
inline constexpr int kUnitSupportFixed = 7;      // MFEM_UNIT_SUPPORT_FIXED
inline constexpr int kUnitForceMatrix = 8;      // MFEM_UNIT_FORCE_MATRIX
inline constexpr int kUnitPick = 9;             // MFEM_UNIT_PICK
inline constexpr int kUnitVelocity = 10;        // MFEM_UNIT_VELOCITY
inline constexpr int kUnitTetCorners = 11;         // MFEM_UNIT_TET_CORNERS
inline constexpr int kUnitTetGradientVolume = 12;  // MFEM_UNIT_TET_GRADIENT_VOLUME
inline constexpr int kUnitPointTetOffset = 13;     // MFEM_UNIT_POINT_TET_OFFSET
inline constexpr int kUnitPointTets = 14;          // MFEM_UNIT_POINT_TETS
inline constexpr int kUnitGradient = 15;           // MFEM_UNIT_GRADIENT
inline constexpr int kUnitTetDifference = 16;      // MFEM_UNIT_TET_DIFFERENCE
inline constexpr int kUnitTetForce = 17;           // MFEM_UNIT_TET_FORCE
inline constexpr int kUnitPickCarrier = 18;        // MFEM_UNIT_PICK_CARRIER
inline constexpr int kUnitPickSimulation = 19;     // MFEM_UNIT_PICK_SIMULATION
inline constexpr int kUnitStiffnessRows = 20;      // MFEM_UNIT_STIFFNESS_ROWS
inline constexpr int kUnitTetPairOffset = 21;      // MFEM_UNIT_TET_PAIR_OFFSET
inline constexpr int kUnitTetPairs = 22;           // MFEM_UNIT_TET_PAIRS
inline constexpr int kUnitTetPairData = 23;        // MFEM_UNIT_TET_PAIR_DATA
inline constexpr int kUnitShellOffset = 24;        // MFEM_UNIT_SHELL_OFFSET
inline constexpr int kUnitShellStencilPoint = 25;  // MFEM_UNIT_SHELL_STENCIL_POINT
inline constexpr int kUnitShellStencil = 26;       // MFEM_UNIT_SHELL_STENCIL
inline constexpr int kUnitShellInverse = 27;       // MFEM_UNIT_SHELL_INVERSE
inline constexpr int kUnitShellPrediction = 28;    // MFEM_UNIT_SHELL_PREDICTION
inline constexpr int kUnitShellGatherOffset = 29;  // MFEM_UNIT_SHELL_GATHER_OFFSET
inline constexpr int kUnitShellGather = 30;        // MFEM_UNIT_SHELL_GATHER

inline constexpr int kSsboPick = 0;    // MFEM_SSBO_PICK
inline constexpr int kSsboStatus = 1;  // MFEM_SSBO_STATUS
inline constexpr int kSsboClock = 2;   // MFEM_SSBO_CLOCK (substep_clock.h)
inline constexpr int kSsboPointStiffening = 3;  // MFEM_SSBO_POINT_STIFFENING (watchdog.h)
inline constexpr int kSsboShellPrediction = 4;  // MFEM_SSBO_SHELL_PREDICTION (stabilization.h)

inline constexpr std::uint32_t kStatusNonFinite = 1u;  // MFEM_STATUS_NONFINITE
inline constexpr std::uint32_t kStatusTooFast = 2u;    // MFEM_STATUS_TOO_FAST
inline constexpr std::uint32_t kPickNone = 0xFFFFFFFFu;  // MFEM_PICK_NONE
inline constexpr int kComputeGroup = 64;                 // MFEM_COMPUTE_GROUP

}  // namespace mfem::sim::gpu::layout
