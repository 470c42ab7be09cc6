# mfem::mesh — every mesh reader, the shared validation pass, the .tet writer, the beam and liver
# generators. Plain C++ (+GLM, TetGen, zlib, tinyxml2): no GL.
add_library(mfem_mesh
  text_scanner.cpp
  file_bytes.cpp
  finish_mesh.cpp
  mesh_stats.cpp
  boundary.cpp
  remesh.cpp
  resample.cpp
  tet_locator.cpp
  vertex_map.cpp
  sniff_format.cpp
  load_mesh.cpp
  read_tet.cpp
  read_tetgen.cpp
  read_gmsh.cpp
  read_vtk_legacy.cpp
  vtk_cells.cpp
  vtk_xml_data.cpp
  read_vtu.cpp
  read_medit.cpp
  read_surface_text.cpp
  read_stl.cpp
  read_ply.cpp
  tetrahedralize.cpp
  tetgen_child.cpp
  write_tet.cpp
  generate_beam.cpp
  generate_liver.cpp
  point_triangle.cpp
  shared_data.cpp)
add_library(mfem::mesh ALIAS mfem_mesh)
target_include_directories(mfem_mesh PUBLIC ${CMAKE_CURRENT_SOURCE_DIR} ${PROJECT_SOURCE_DIR}/src)
target_compile_definitions(mfem_mesh PRIVATE MFEM_SHARED_DATA_DIR="${MFEM_SHARED_DATA_DIR}")
target_link_libraries(mfem_mesh PUBLIC glm::glm PRIVATE TetGen::TetGen ZLIB::ZLIB tinyxml2::tinyxml2)
mfem_target_warnings(mfem_mesh)

add_executable(meshless-mesh tool/meshless_mesh_main.cpp)
target_link_libraries(meshless-mesh PRIVATE mfem::mesh)
mfem_target_warnings(meshless-mesh)
