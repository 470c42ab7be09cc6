# mfem::sim: settings + scene files (src/sim) and the double-precision CPU reference solver (cpu/).
# No GL here; the GPU port (gpu/, mfem_sim_gpu) and the FEM baseline (fem/, mfem_fem) build on it.
add_library(mfem_sim
  settings.cpp
  scene.cpp
  watchdog_policy.cpp
  cpu/elasticity.cpp
  cpu/precompute.cpp
  cpu/neighbour_grid.cpp
  cpu/point_response.cpp
  cpu/rest_spectrum.cpp
  cpu/cpu_solver.cpp
  cpu/state_watchdog.cpp
  cpu/thread_pool.cpp)
add_library(mfem::sim ALIAS mfem_sim)
target_include_directories(mfem_sim PUBLIC ${PROJECT_SOURCE_DIR}/src)
target_link_libraries(mfem_sim PUBLIC mfem::mesh glm::glm PRIVATE nlohmann_json::nlohmann_json Eigen3::Eigen Threads::Threads)
mfem_target_warnings(mfem_sim)

add_subdirectory(gpu)
add_subdirectory(fem)
