// The tet stabilisation's corner weights, the GLSL twin of core::cornerWeight (docs/DESIGN.md
// section 2, Tet stabilisation): M_a = I/8 + 1/2 (X_a - X_c) g_a^T for corner a of a tet with rest
// centroid X_c and rest gradient g_a, so that Fhat_t = I + sum_a (F_a - I) M_a is the gradient the
// corners' MLS F predict for the tet (exact for quadratic fields whose F they carry exactly).
mat3 cornerWeight(vec3 offset, vec3 g) { return mat3(0.125) + 0.5 * outerProduct(offset, g); }
