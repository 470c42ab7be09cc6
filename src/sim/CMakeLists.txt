# mfem::sim_core: settings, scene files and the backend-neutral physics core (core/: precompute,
# elasticity, point response, rest spectrum, step policy, material table). No GL.
add_library(mfem_sim_core
  core/settings.cpp
  core/material_model.cpp
  core/step_policy.cpp
  scene.cpp
  core/watchdog_policy.cpp
  core/elasticity.cpp
  core/precompute.cpp
  core/integration_correction.cpp
  core/neighbour_grid.cpp
  core/point_response.cpp
  core/shell_penalty.cpp
  core/rest_spectrum.cpp
  core/stiffness_rows.cpp
  core/thread_pool.cpp)
add_library(mfem::sim_core ALIAS mfem_sim_core)
target_include_directories(mfem_sim_core PUBLIC ${PROJECT_SOURCE_DIR}/src)
target_link_libraries(mfem_sim_core PUBLIC mfem::mesh glm::glm PRIVATE nlohmann_json::nlohmann_json Eigen3::Eigen Threads::Threads)
mfem_target_warnings(mfem_sim_core)

# mfem::sim: the double-precision CPU runner of the core (cpu/) and its watchdog. No GL here; the
# GPU runner (gpu/, mfem_sim_gpu) builds on the core alone, the FEM baseline (fem/, mfem_fem) on this.
add_library(mfem_sim
  cpu/cpu_solver.cpp
  cpu/state_watchdog.cpp)
add_library(mfem::sim ALIAS mfem_sim)
target_link_libraries(mfem_sim PUBLIC mfem::sim_core PRIVATE Threads::Threads)
mfem_target_warnings(mfem_sim)

add_subdirectory(gpu)
add_subdirectory(fem)
