find_package(GTest REQUIRED)
include(GoogleTest)

# Helpers every test executable may use: where the shared datasets are, the headless GL fixture.
add_library(mfem_test_support INTERFACE)
target_include_directories(mfem_test_support INTERFACE ${CMAKE_CURRENT_SOURCE_DIR}/support)
target_compile_definitions(mfem_test_support INTERFACE
  MFEM_SHARED_DATA_DIR="${MFEM_SHARED_DATA_DIR}"
  MFEM_DATA_DIR="${MFEM_DATA_DIR}"
  MFEM_SHADER_DIR="${MFEM_SHADER_DIR}"
  MFEM_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
  MFEM_BINARY_DIR="${PROJECT_BINARY_DIR}")
target_link_libraries(mfem_test_support INTERFACE GTest::gtest GTest::gtest_main)

# mfem_add_tests(stage libs...): one executable per stage, sources = *_test.cpp in the calling folder (not recursive).
function(mfem_add_tests stage)
  file(GLOB sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*_test.cpp)
  add_executable(mfem_${stage}_tests ${sources})
  target_link_libraries(mfem_${stage}_tests PRIVATE mfem_test_support ${ARGN})
  mfem_target_warnings(mfem_${stage}_tests)
  gtest_discover_tests(mfem_${stage}_tests DISCOVERY_TIMEOUT 60 PROPERTIES LABELS ${stage})
endfunction()

# fuzz: the regression replay always; the libFuzzer targets only with MFEM_FUZZ=ON (inside).
foreach(stage mesh gl sim render app bench fuzz robustness)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${stage}/CMakeLists.txt)
    add_subdirectory(${stage})
  endif()
endforeach()
