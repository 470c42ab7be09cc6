// MLS weight kernels of s = r / h, the float twins of src/sim/core/elasticity.h (same names, same
// argument order). Zero for s >= 1 and s < 0; no normalisation (it cancels in d_ij).
// kernelWeight dispatches on the MFEM_KERNEL_* define of the program prologue (normal by default).
#ifndef MFEM_KERNELS_GLSL
#define MFEM_KERNELS_GLSL

#if !defined(MFEM_KERNEL_NORMAL) && !defined(MFEM_KERNEL_SPIKY) && !defined(MFEM_KERNEL_BLOBBY)
#define MFEM_KERNEL_NORMAL 1
#endif

// "normal": (1 - s^2)^3, Müller et al. 2004 Eq. 6 (the poly6 of SPH).
float kernelPoly6(float s) {
  if (s < 0.0 || s >= 1.0) return 0.0;
  float t = 1.0 - s * s;
  return t * t * t;
}

// (1 - s)^3, the shape of Müller et al. 2003's spiky kernel.
float kernelSpiky(float s) {
  if (s < 0.0 || s >= 1.0) return 0.0;
  float t = 1.0 - s;
  return t * t * t;
}

// exp(-4 s^2) - exp(-4): truncated Gaussian blob, our definition (the paper's formula was lost).
float kernelBlobby(float s) {
  if (s < 0.0 || s >= 1.0) return 0.0;
  return exp(-4.0 * s * s) - exp(-4.0);
}

// W(r, h) of the compiled kernel; r >= 0, h > 0 in metres.
float kernelWeight(float r, float h) {
  float s = r / h;
#if defined(MFEM_KERNEL_SPIKY)
  return kernelSpiky(s);
#elif defined(MFEM_KERNEL_BLOBBY)
  return kernelBlobby(s);
#else
  return kernelPoly6(s);
#endif
}

// The drag spring's weight W(r, h) / W(0, h) (dragWeight in elasticity.h): 1 at the grabbed point.
float dragWeight(float r, float h) { return kernelWeight(r, h) / kernelWeight(0.0, h); }

#endif
