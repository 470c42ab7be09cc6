# Tests of mfem::app: command line, camera, input, export, headless runs of the real binary, the
# scripted drag (no readback), and the window under xvfb-run.
mfem_add_tests(app mfem::app)
find_path(MFEM_STB_INCLUDE_DIR stb_image.h PATH_SUFFIXES stb REQUIRED)
target_include_directories(mfem_app_tests PRIVATE ${MFEM_STB_INCLUDE_DIR})
target_link_libraries(mfem_app_tests PRIVATE ${MFEM_STB_LIBRARY} ${CMAKE_DL_LIBS})
target_compile_definitions(mfem_app_tests PRIVATE MFEM_APP_EXE="$<TARGET_FILE:meshless-fem>")
add_dependencies(mfem_app_tests meshless-fem)
