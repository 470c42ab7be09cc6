# One library per stage of the data flow; dependencies point one way:
# mesh <- sim(cpu) ; gl <- sim(gpu), render <- app
foreach(stage mesh gl sim render app bench)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${stage}/CMakeLists.txt)
    add_subdirectory(${stage})
  endif()
endforeach()
