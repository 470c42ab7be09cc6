# Robustness: hostile files (limits), the solver soak, and the program's failure paths (cli/).
# The soak also builds as a tool: meshless-soak --help-less flags, see soak_main.cpp.
add_library(mfem_robustness_support STATIC bomb_files.cpp soak.cpp)
target_include_directories(mfem_robustness_support PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(mfem_robustness_support PUBLIC mfem::mesh mfem::sim PRIVATE ZLIB::ZLIB)
mfem_target_warnings(mfem_robustness_support)

mfem_add_tests(robustness mfem_robustness_support mfem::mesh mfem::sim)

add_executable(meshless-soak soak_main.cpp)
target_link_libraries(meshless-soak PRIVATE mfem_robustness_support)
mfem_target_warnings(meshless-soak)

# The GPU body of the soak (needs GL): meshless-soak --backend gpu and tests/robustness/gpu.
add_library(mfem_robustness_gpu_support STATIC soak_gpu.cpp)
target_link_libraries(mfem_robustness_gpu_support PUBLIC mfem_robustness_support mfem::sim_gpu)
mfem_target_warnings(mfem_robustness_gpu_support)
target_link_libraries(meshless-soak PRIVATE mfem_robustness_gpu_support)
add_subdirectory(gpu)

add_subdirectory(cli)
target_compile_definitions(meshless-soak PRIVATE MFEM_DATA_DIR="${MFEM_DATA_DIR}")
