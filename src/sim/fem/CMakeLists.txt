# mfem::fem: corotated linear tetrahedral FEM (Müller & Gross 2004), the conventional baseline.
# CPU, double precision, Eigen sparse + conjugate gradient. Needs only the TetMesh contract header.
add_library(mfem_fem
  tet_element.cpp
  sparse_assembly.cpp
  corotated_fem.cpp
  static_solve.cpp
  time_integration.cpp
  beam_files.cpp)
add_library(mfem::fem ALIAS mfem_fem)
target_include_directories(mfem_fem PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/../..)
target_link_libraries(mfem_fem PUBLIC Eigen3::Eigen glm::glm)
if(TARGET mfem_mesh)
  target_link_libraries(mfem_fem PUBLIC mfem_mesh)
endif()
mfem_target_warnings(mfem_fem)

if(TARGET mfem_mesh)
  add_executable(meshless-fem-baseline tool/baseline_main.cpp tool/baseline_options.cpp)
  target_link_libraries(meshless-fem-baseline PRIVATE mfem_fem mfem_mesh)
  target_compile_definitions(meshless-fem-baseline PRIVATE MFEM_SHARED_DATA_DIR="${MFEM_SHARED_DATA_DIR}")
  mfem_target_warnings(meshless-fem-baseline)
endif()
