add_library(mfem_gl
  handles.cpp
  shader.cpp
  debug.cpp
  headless_context.cpp
  status_readback.cpp)
add_library(mfem::gl ALIAS mfem_gl)
target_include_directories(mfem_gl PUBLIC ${PROJECT_SOURCE_DIR}/src)
target_compile_definitions(mfem_gl PRIVATE MFEM_SHADER_DIR="${MFEM_SHADER_DIR}")
target_link_libraries(mfem_gl PUBLIC GLEW::GLEW OpenGL::GL OpenGL::EGL glm::glm)
mfem_target_warnings(mfem_gl)
