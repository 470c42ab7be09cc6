# mfem::render: HAPT volume rendering of a deforming tet mesh (depth keys, GPU radix sort,
# projected tetrahedra with partial pre-integration) plus surface / wireframe / point inspection.
add_library(mfem_render
  camera.cpp
  transfer_function.cpp
  preintegration.cpp
  mesh_features.cpp
  radix_sort.cpp
  renderer.cpp
  renderer_passes.cpp
  grab_marker.cpp
  offscreen.cpp
  png.cpp)
add_library(mfem::render ALIAS mfem_render)
target_include_directories(mfem_render PUBLIC ${PROJECT_SOURCE_DIR}/src)
target_link_libraries(mfem_render PUBLIC mfem::gl mfem::mesh glm::glm)
mfem_target_warnings(mfem_render)
