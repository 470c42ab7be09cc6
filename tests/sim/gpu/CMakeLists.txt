# GPU solver tests (headless EGL, llvmpipe in CI): every pass against the CPU reference.
mfem_add_tests(sim_gpu mfem::sim_gpu mfem::sim mfem::mesh)
