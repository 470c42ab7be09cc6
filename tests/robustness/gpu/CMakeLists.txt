# The soak on the GPU solver (headless EGL; llvmpipe in CI): the same driver as the CPU soak.
mfem_add_tests(robustness_gpu mfem_robustness_gpu_support mfem::mesh)
