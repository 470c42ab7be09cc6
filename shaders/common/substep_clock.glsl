// The substep clock's storage block (src/sim/gpu/substep_clock.h), shared by STRAIN (writes the
// stiffening), clock.comp (turns it into the substep's dt) and FORCE (reads the dt).
#ifndef MFEM_SUBSTEP_CLOCK_GLSL
#define MFEM_SUBSTEP_CLOCK_GLSL

#include "layout.glsl"

layout(std430, binding = MFEM_SSBO_CLOCK) buffer SubstepClock {
  uint clockStiffeningBits;  // the guard's stiffening of this substep's STRAIN (core::guardStiffening), float bits (0 = none yet)
  float clockDt;          // this substep's dt, s (clock.comp; FORCE reads it)
  float clockElapsed;     // time the frame has simulated so far, s
  float clockFraction;    // clockElapsed / the frame's planned time (1 for a full frame)
};

#endif
