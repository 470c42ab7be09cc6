// Attribute locations, texture units and storage-buffer bindings of the simulation passes,
// defined once. src/sim/gpu/layout.h holds the same numbers as constexprs; tests/sim/gpu/
// layout_test.cpp parses this file and checks that the two agree.
#ifndef MFEM_LAYOUT_GLSL
#define MFEM_LAYOUT_GLSL

// Vertex attributes of STRAIN and FORCE: the read set's own point, one vertex per sample point.
#define MFEM_LOC_POSITION 0  // vec4: x (world, m), w unused
#define MFEM_LOC_VELOCITY 1  // vec4: v (m/s), w unused

// Texture units (texture buffers).
#define MFEM_UNIT_POSITION 0          // samplerBuffer RGBA32F: read-set positions x_j
#define MFEM_UNIT_NEIGHBOURS 1        // usamplerBuffer RGBA32UI: (bits of d_ij.xyz, j) per forward pair
#define MFEM_UNIT_NEIGHBOUR_OFFSET 2  // usamplerBuffer R32UI: forward CSR offsets, #N + 1
#define MFEM_UNIT_REVERSE 3           // usamplerBuffer RGBA32UI: (bits of d_kp.xyz, k) per reverse pair
#define MFEM_UNIT_REVERSE_OFFSET 4    // usamplerBuffer R32UI: reverse CSR offsets, #N + 1
#define MFEM_UNIT_SELF_VECTOR_VOLUME 5  // samplerBuffer RGBA32F: (d_i.xyz 1/m, volume m^3)
#define MFEM_UNIT_REST_POSITION_MASS 6  // samplerBuffer RGBA32F: (rest position X m, mass kg)
#define MFEM_UNIT_SUPPORT_FIXED 7       // samplerBuffer RGBA32F: (support h m, fixed 0/1, 0, 0)
#define MFEM_UNIT_FORCE_MATRIX 8      // samplerBuffer RGBA32F: G, 3 texels per point (see strain.vert)
#define MFEM_UNIT_PICK 9              // usamplerBuffer RGBA32UI: the pick record (pick_record.glsl)
#define MFEM_UNIT_VELOCITY 10         // samplerBuffer RGBA32F: read-set velocities (watchdog)
// The tet stabilisation (bound only when it is on; stabilize.vert, tet_difference.vert, stabilize_energy.vert).
#define MFEM_UNIT_TET_CORNERS 11          // usamplerBuffer RGBA32UI: #T corner indices
#define MFEM_UNIT_TET_GRADIENT_VOLUME 12  // samplerBuffer RGBA32F: texel 4t+a = (g_a 1/m, V_t m^3)
#define MFEM_UNIT_POINT_TET_OFFSET 13     // usamplerBuffer R32UI: point -> tet CSR offsets, #N + 1
#define MFEM_UNIT_POINT_TETS 14           // usamplerBuffer R32UI: 4 t + a per corner a of tet t at the point
#define MFEM_UNIT_GRADIENT 15             // samplerBuffer RGBA32F: F_i, 3 texels per point (columns, w = u_i's components)
#define MFEM_UNIT_TET_DIFFERENCE 16       // samplerBuffer RGBA32F: V_t (F_t - Fbar_t), 3 texels per tet
#define MFEM_UNIT_TET_FORCE 17            // samplerBuffer RGBA32F: (tet force h_p N, 0) per point
#define MFEM_UNIT_TET_PAIR_OFFSET 21      // usamplerBuffer R32UI: point -> tet pair CSR offsets, #N + 1
#define MFEM_UNIT_TET_PAIRS 22            // usamplerBuffer R32UI: q per tet pair (PointData::tetPairs)
#define MFEM_UNIT_TET_PAIR_DATA 23        // samplerBuffer RGBA32F: 2 texels per tet pair, (a_pq, w_pq), (c_pq, b_pq)
// The shell penalty (bound with the tet stabilisation; shell_penalty.glsl, shell_fit.comp).
#define MFEM_UNIT_SHELL_OFFSET 24          // usamplerBuffer R32UI: shell point -> stencil CSR offsets, #S + 1
#define MFEM_UNIT_SHELL_STENCIL_POINT 25   // usamplerBuffer R32UI: q per stencil entry
#define MFEM_UNIT_SHELL_STENCIL 26         // samplerBuffer RGBA32F: (y = (X_q - X_i) / h_i, W_e) per stencil entry
#define MFEM_UNIT_SHELL_INVERSE 27         // samplerBuffer RGBA32F: 60 texels per shell point, A^-1 then M = A^-1 + A^-1 R A^-1, row a in 3 texels
#define MFEM_UNIT_SHELL_PREDICTION 28      // samplerBuffer RGBA32F: (z_e, 0) per stencil entry (pass SHELL_FIT)
#define MFEM_UNIT_SHELL_GATHER_OFFSET 29   // usamplerBuffer R32UI: point -> shell gather CSR offsets, #N + 1
#define MFEM_UNIT_SHELL_GATHER 30          // usamplerBuffer RG32UI: (stencil entry e, shell point r)
// A pick among shown vertices that are not the simulation points (pick.comp, src/sim/gpu/picker.h).
#define MFEM_UNIT_PICK_CARRIER 18     // usamplerBuffer R32UI: the simulation point carrying each shown vertex
#define MFEM_UNIT_PICK_SIMULATION 19  // samplerBuffer RGBA32F: the simulation points' positions
// The substep rule's per-point share of the spectrum (src/sim/core/stiffness_rows.h; STRAIN, the watchdog).
#define MFEM_UNIT_STIFFNESS_ROWS 20  // samplerBuffer RGBA32F: (weight V_i D_i m^2, row scale, guard r_i, 0)

// Shader storage bindings (compute passes; the clock also STRAIN and FORCE).
#define MFEM_SSBO_PICK 0    // the pick record (pick_record.glsl)
#define MFEM_SSBO_STATUS 1  // the watchdog's status words (status_block.glsl)
// The substep clock (substep_clock.glsl): SubstepClock {uint stiffeningBits[2]; float dt[2], elapsed[2],
// fraction}, written by STRAIN (vertex-shader atomics) and FORCE (its vertex 0), read by FORCE.
#define MFEM_SSBO_CLOCK 2
// The watchdog's per-point stiffening (watchdog.comp writes, row_stiffening.comp gathers), #N floats.
#define MFEM_SSBO_POINT_STIFFENING 3
// The shell penalty's per-entry predictions (shell_fit.comp writes; STABILIZE reads them as MFEM_UNIT_SHELL_PREDICTION).
#define MFEM_SSBO_SHELL_PREDICTION 4

// Watchdog status bits.
#define MFEM_STATUS_NONFINITE 1u
#define MFEM_STATUS_TOO_FAST 2u

#define MFEM_PICK_NONE 0xFFFFFFFFu
#define MFEM_COMPUTE_GROUP 64

#endif
