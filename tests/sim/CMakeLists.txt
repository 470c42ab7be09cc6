# CPU tests of mfem::sim (no GL): elasticity kernels, precompute, solver invariants, scene files.
mfem_add_tests(sim mfem::sim nlohmann_json::nlohmann_json Eigen3::Eigen)

add_subdirectory(gpu)
add_subdirectory(fem)
