// Texture units and storage bindings of the render passes, defined once. src/render/renderer_gpu.h
// holds the same numbers (namespace unit, kKeysBinding); tests/render/render_layout_test.cpp checks
// that the two agree and that the linked programs use them.
#ifndef MFEM_RENDER_UNITS_GLSL
#define MFEM_RENDER_UNITS_GLSL

#define MFEM_RENDER_UNIT_POSITION 0  // samplerBuffer RGBA32F: #V vec4, xyz world, w ignored
#define MFEM_RENDER_UNIT_SCALAR 1    // samplerBuffer R32F: vertex v's scalar at v * stride + offset
#define MFEM_RENDER_UNIT_TETS 2      // usamplerBuffer RGBA32UI: #T uvec4 vertex indices
#define MFEM_RENDER_UNIT_TRANSFER 3  // sampler1D RGBA: colour, relative extinction
#define MFEM_RENDER_UNIT_HAPT_TABLE 4  // sampler3D RGBA32F: mean colour, mean extinction (front, back, chord)
#define MFEM_RENDER_UNIT_DISTANCE 5  // samplerBuffer R32F: #V normalised distance to the surface
#define MFEM_RENDER_UNIT_PICK 6      // usamplerBuffer RGBA32UI: the solver's pick record (grab marker)
#define MFEM_RENDER_SSBO_KEYS 0      // depth_keys.comp's sort keys
#define MFEM_RENDER_SSBO_RANGE 1     // scalar_range.comp's {low, high} order-preserving bits ...
#define MFEM_RENDER_UBO_RANGE 0      // ... read back by the render passes as a uniform block

#endif
