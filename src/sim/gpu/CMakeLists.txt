# mfem::sim_gpu: the GPU port of the meshless FEM step (transform-feedback passes, picking,
# watchdog). Shaders are read at run time from MFEM_SHADER_DIR (shaders/sim, shaders/common).
add_library(mfem_sim_gpu
  static_data.cpp
  passes.cpp
  stabilization.cpp
  picker.cpp
  watchdog.cpp
  substep_clock.cpp
  gpu_solver.cpp)
add_library(mfem::sim_gpu ALIAS mfem_sim_gpu)
target_link_libraries(mfem_sim_gpu PUBLIC mfem::sim_core mfem::gl)
mfem_target_warnings(mfem_sim_gpu)
