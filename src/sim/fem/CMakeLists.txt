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
target_link_libraries(mfem_fem PUBLIC mfem::mesh Eigen3::Eigen glm::glm)
mfem_target_warnings(mfem_fem)

add_executable(meshless-fem-baseline tool/baseline_main.cpp tool/baseline_options.cpp)
target_link_libraries(meshless-fem-baseline PRIVATE mfem_fem mfem_mesh)
mfem_target_warnings(meshless-fem-baseline)
