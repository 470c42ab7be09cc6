mfem_add_tests(mesh mfem::mesh)
# Tests may use the library's internal headers (readers, scanner) and call the CLI.
target_include_directories(mfem_mesh_tests PRIVATE ${PROJECT_SOURCE_DIR}/src/mesh)
target_compile_definitions(mfem_mesh_tests PRIVATE MESHLESS_MESH_EXE="$<TARGET_FILE:meshless-mesh>")
add_dependencies(mfem_mesh_tests meshless-mesh)
