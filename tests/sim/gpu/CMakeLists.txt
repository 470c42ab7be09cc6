# GPU solver tests (headless EGL, llvmpipe in CI): every pass against the CPU reference.
if(TARGET mfem_mesh)
  mfem_add_tests(sim_gpu mfem::sim_gpu mfem::mesh)
  target_compile_definitions(mfem_sim_gpu_tests PRIVATE MFEM_HAVE_MESH_LOADER=1)
else()
  mfem_add_tests(sim_gpu mfem::sim_gpu)
endif()
