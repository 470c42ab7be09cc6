# meshless-bench: prints timing tables (never a test). Each bench_*.cpp registers one subcommand.
file(GLOB bench_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_executable(meshless-bench ${bench_sources})
target_include_directories(meshless-bench PRIVATE ${PROJECT_SOURCE_DIR}/src)
target_compile_definitions(meshless-bench PRIVATE MFEM_DATA_DIR="${MFEM_DATA_DIR}")
target_link_libraries(meshless-bench PRIVATE mfem_mesh mfem_sim mfem_sim_gpu mfem_fem mfem_render mfem_app Threads::Threads)
mfem_target_warnings(meshless-bench)
