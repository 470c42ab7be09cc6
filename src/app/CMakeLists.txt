# mfem::app: everything of the program `meshless-fem` but main(): command line, scene opening,
# backend adapters, headless runner, export, GLFW window, camera, input, ImGui panels.
# Debian's libimgui.a leaves its stb_truetype / stb_rect_pack to libstb (not in cmake/FindImGui.cmake).
find_library(MFEM_STB_LIBRARY NAMES stb REQUIRED)

add_library(mfem_app
  options.cpp
  paths.cpp
  open_input.cpp
  cpu_simulation.cpp
  make_simulation.cpp
  mapped_simulation.cpp
  resolution_table.cpp
  point_fields.cpp
  vtu_writer.cpp
  export_state.cpp
  summary.cpp
  input.cpp
  orbit_camera.cpp
  gpu_simulation.cpp
  session.cpp
  screenshot.cpp
  viewer.cpp
  headless.cpp
  frame_timer.cpp
  viewer_state.cpp
  panel_simulation.cpp
  panel_rendering.cpp
  panel_scene.cpp
  imgui_layer.cpp
  window.cpp)
add_library(mfem::app ALIAS mfem_app)
target_include_directories(mfem_app PUBLIC ${PROJECT_SOURCE_DIR}/src)
target_compile_definitions(mfem_app PRIVATE MFEM_DATA_DIR="${MFEM_DATA_DIR}")
target_link_libraries(mfem_app PUBLIC mfem::sim mfem::sim_gpu mfem::render mfem::mesh mfem::gl glm::glm
                                       ImGui::ImGui ${MFEM_STB_LIBRARY} glfw)
mfem_target_warnings(mfem_app)

add_executable(meshless-fem main.cpp)
target_link_libraries(meshless-fem PRIVATE mfem::app)
mfem_target_warnings(meshless-fem)
