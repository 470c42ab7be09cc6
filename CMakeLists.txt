cmake_minimum_required(VERSION 3.25)
project(meshless-fem VERSION 0.1 LANGUAGES C CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE RelWithDebInfo CACHE STRING "" FORCE)
endif()
set(CMAKE_RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/bin)
list(APPEND CMAKE_MODULE_PATH ${CMAKE_CURRENT_SOURCE_DIR}/cmake)

option(MFEM_BUILD_TESTS "Build the test suite" ${PROJECT_IS_TOP_LEVEL})
option(MFEM_WARNINGS_AS_ERRORS "Treat warnings on our targets as errors" OFF)
option(MFEM_SANITIZE "AddressSanitizer + UndefinedBehaviorSanitizer on every target" OFF)
option(MFEM_FUZZ "Build libFuzzer targets (needs clang)" OFF)

if(MFEM_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=undefined)
  add_link_options(-fsanitize=address,undefined)
endif()

find_package(PkgConfig REQUIRED)
find_package(OpenGL REQUIRED COMPONENTS OpenGL EGL)
find_package(GLEW REQUIRED)
find_package(glfw3 REQUIRED)
find_package(glm REQUIRED)
find_package(ImGui REQUIRED)
find_package(TetGen REQUIRED)
find_package(ZLIB REQUIRED)
find_package(tinyxml2 REQUIRED)
find_package(nlohmann_json REQUIRED)
find_package(Eigen3 REQUIRED NO_MODULE)
find_package(Threads REQUIRED)

# Where the program finds its shaders and data; both can be overridden at run time
# (MFEM_SHADER_DIR / MFEM_DATA_DIR environment variables or command-line flags).
set(MFEM_SHADER_DIR ${CMAKE_CURRENT_SOURCE_DIR}/shaders)
set(MFEM_DATA_DIR ${CMAKE_CURRENT_SOURCE_DIR}/data)
set(MFEM_SHARED_DATA_DIR ${CMAKE_CURRENT_SOURCE_DIR}/../shared/data)

# Warnings on our own targets only.
function(mfem_target_warnings target)
  target_compile_options(${target} PRIVATE -Wall -Wextra -Wpedantic)
  if(MFEM_WARNINGS_AS_ERRORS)
    target_compile_options(${target} PRIVATE -Werror)
  endif()
endfunction()

add_subdirectory(src)
if(MFEM_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
