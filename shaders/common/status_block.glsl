// The watchdog's status words (src/sim/gpu/records.h StatusWords; src/sim/gpu/watchdog.h), 32
// bytes (three of padding), cleared to 0 before each check: watchdog.comp, inverted.comp and row_stiffening.comp
// accumulate into all but the fourth with atomics, and the C++ copies the fourth from the substep
// clock after the dispatches.
#ifndef MFEM_STATUS_BLOCK_GLSL
#define MFEM_STATUS_BLOCK_GLSL

#include "layout.glsl"

layout(std430, binding = MFEM_SSBO_STATUS) buffer Status {
  uint status;              // MFEM_STATUS_* bits (watchdog.comp, atomicOr)
  uint stretchBits;         // largest principal stretch of any point's F (no unit), float bits (watchdog.comp, atomicMax)
  uint inverted;            // render tets with negative deformed volume (inverted.comp, atomicAdd)
  float simulatedFraction;  // clockFraction of the frame just checked (no shader writes it)
  uint stiffeningBits;      // the plan's stiffening core::rowStiffening, float bits (row_stiffening.comp, atomicMax)
  uint padding0, padding1, padding2;  // the block's size rounded to 16 bytes, as drivers report it
};

#endif
