# Fuzzing of every mesh reader (see read_as.h).
#  - always: mfem_fuzz_regression_tests replays tests/fuzz/regressions/<reader>/* (each must give a
#    MeshError) and checks that the hand-made seeds in corpus/<reader>/ load.
#  - MFEM_FUZZ=ON (clang): one libFuzzer executable per reader, fuzz_<reader>, linked against an
#    instrumented copy of the mesh library's sources, and the seed corpora copied into
#    <build>/tests/fuzz/corpus/<reader>/ (hand seeds + the shared datasets of that format).
#    Run them with tests/fuzz/run_fuzzers.sh.
add_library(mfem_fuzz_read_as STATIC read_as.cpp)
target_include_directories(mfem_fuzz_read_as PUBLIC ${CMAKE_CURRENT_SOURCE_DIR} ${PROJECT_SOURCE_DIR}/src/mesh)
target_link_libraries(mfem_fuzz_read_as PUBLIC mfem::mesh)
mfem_target_warnings(mfem_fuzz_read_as)

mfem_add_tests(fuzz_regression mfem_fuzz_read_as mfem::mesh)
target_compile_definitions(mfem_fuzz_regression_tests PRIVATE MFEM_FUZZ_DIR="${CMAKE_CURRENT_SOURCE_DIR}")

if(NOT MFEM_FUZZ)
  return()
endif()
if(NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
  message(FATAL_ERROR "MFEM_FUZZ=ON needs clang (configure with CC=clang CXX=clang++)")
endif()

set(fuzz_flags -fsanitize=fuzzer-no-link,address,undefined -fno-sanitize-recover=undefined -fno-omit-frame-pointer)
# The mesh library again, with coverage instrumentation for libFuzzer (mfem_mesh itself is untouched).
get_target_property(mesh_sources mfem_mesh SOURCES)
get_target_property(mesh_dir mfem_mesh SOURCE_DIR)
list(TRANSFORM mesh_sources PREPEND ${mesh_dir}/)
add_library(mfem_mesh_fuzzing STATIC ${mesh_sources} read_as.cpp)
target_include_directories(mfem_mesh_fuzzing PUBLIC ${mesh_dir} ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(mfem_mesh_fuzzing PUBLIC glm::glm PRIVATE TetGen::TetGen ZLIB::ZLIB tinyxml2::tinyxml2)
get_target_property(mesh_definitions mfem_mesh COMPILE_DEFINITIONS)  # e.g. MFEM_SHARED_DATA_DIR
target_compile_definitions(mfem_mesh_fuzzing PRIVATE ${mesh_definitions})
target_compile_options(mfem_mesh_fuzzing PRIVATE ${fuzz_flags})
target_link_options(mfem_mesh_fuzzing PUBLIC -fsanitize=fuzzer,address,undefined)

# Shared datasets used as seeds, per reader (a missing file is skipped: the hand seeds remain).
set(shared ${MFEM_SHARED_DATA_DIR})
set(seeds_tet ${MFEM_DATA_DIR}/beam.tet)
set(seeds_gmsh ${shared}/liver/liver.msh ${shared}/liver/liver2.msh ${shared}/gmsh_samples_sofa/cube_low_res.msh
    ${shared}/gmsh_samples_sofa/msh4_cube.msh)
set(seeds_vtk_legacy ${shared}/vtk_post/post.vtk ${shared}/sofa_logo_volume/SOFA_volume.vtk)
set(seeds_vtu ${shared}/armadillo_sofa/Armadillo_Tetra_4406.vtu ${shared}/bunny_sofa/Bunny.vtk ${shared}/ossicles/Ossicles.vtu)
set(seeds_obj ${shared}/liver/liver.obj)
set(seeds_stl ${shared}/bunny_sofa/Bunny.stl)

add_custom_target(mfem_fuzz_all)
foreach(reader IN ITEMS tet hapt_off tetgen gmsh vtk_legacy vtu medit obj off_surface stl ply)
  add_executable(fuzz_${reader} fuzz_target.cpp)
  target_compile_definitions(fuzz_${reader} PRIVATE MFEM_FUZZ_READER="${reader}")
  target_compile_options(fuzz_${reader} PRIVATE -fsanitize=fuzzer,address,undefined -fno-sanitize-recover=undefined)
  target_link_libraries(fuzz_${reader} PRIVATE mfem_mesh_fuzzing)
  mfem_target_warnings(fuzz_${reader})
  set(corpus ${CMAKE_CURRENT_BINARY_DIR}/corpus/${reader})
  set(copy_seeds COMMAND ${CMAKE_COMMAND} -E make_directory ${corpus}
      COMMAND ${CMAKE_COMMAND} -E copy_directory ${CMAKE_CURRENT_SOURCE_DIR}/corpus/${reader} ${corpus})
  foreach(seed IN LISTS seeds_${reader})
    if(EXISTS ${seed})
      list(APPEND copy_seeds COMMAND ${CMAKE_COMMAND} -E copy_if_different ${seed} ${corpus})
    endif()
  endforeach()
  add_custom_command(TARGET fuzz_${reader} POST_BUILD ${copy_seeds} VERBATIM)
  add_dependencies(mfem_fuzz_all fuzz_${reader})
endforeach()

# The TetGen pair travels as one input (.node text, "%%ele" line, .ele text; see read_as.h).
set(pair_node ${shared}/beam_benchmark/b20.node)
set(pair_ele ${shared}/beam_benchmark/b20.ele)
if(EXISTS ${pair_node} AND EXISTS ${pair_ele})
  file(READ ${pair_node} node_text)
  file(READ ${pair_ele} ele_text)
  file(WRITE ${CMAKE_CURRENT_BINARY_DIR}/corpus/tetgen/b20_pair "${node_text}\n%%ele\n${ele_text}")
endif()
