# cmake -DBENCH=<meshless-bench> -DOUT=<dir> [-DCHECK_ONLY=1] -P check_report.cmake
# Runs the quick report into OUT (emptied first; CHECK_ONLY=1 checks an existing OUT instead) and
# fails with a message naming the file and the reason when an output is missing, empty, malformed or
# trivially small, or when the GPU rows (b20) are missing or disagree with the CPU reference.
include(${CMAKE_CURRENT_LIST_DIR}/csv_rows.cmake)
if(NOT CHECK_ONLY)
  file(REMOVE_RECURSE "${OUT}")
  execute_process(COMMAND "${BENCH}" report "${OUT}" --quick RESULT_VARIABLE rc)
  if(NOT rc EQUAL 0)
    message(FATAL_ERROR "meshless-bench report --quick exited with ${rc}")
  endif()
endif()

# REPORT.md: all five sections, none failed, every linked figure present.
file(READ "${OUT}/REPORT.md" report)
foreach(section "## 1. Static" "## 2. Error" "## 3. Stability" "## 4. Extreme" "## 5. Frame")
  string(FIND "${report}" "${section}" at)
  if(at EQUAL -1)
    message(FATAL_ERROR "${OUT}/REPORT.md: section '${section}' missing")
  endif()
endforeach()
string(FIND "${report}" "FAILED" failed)
if(NOT failed EQUAL -1)
  message(FATAL_ERROR "${OUT}/REPORT.md: an experiment FAILED")
endif()
# Parentheses only: a "]" in a list element would break CMake's list splitting.
string(REGEX MATCHALL "[(][a-z_]+[.]png[)]" links "${report}")
list(LENGTH links linkCount)
if(linkCount LESS 5)
  message(FATAL_ERROR "${OUT}/REPORT.md: only ${linkCount} figures linked, expected at least 5")
endif()

# Each PNG: the signature, 1000 x 700 from the IHDR chunk, and more than a blank canvas compresses to
# (a white 1000 x 700 PNG is ~3 KB; axes, labels and curves make 20-50 KB).
set(minPngBytes 10000)
foreach(link ${links})
  string(REGEX REPLACE "^[(]|[)]$" "" png "${link}")
  set(path "${OUT}/${png}")
  if(NOT EXISTS "${path}")
    message(FATAL_ERROR "${path}: linked from REPORT.md but missing")
  endif()
  file(SIZE "${path}" bytes)
  file(READ "${path}" head LIMIT 24 HEX)
  string(SUBSTRING "${head}" 0 16 signature)
  string(SUBSTRING "${head}" 32 16 size)
  if(NOT signature STREQUAL "89504e470d0a1a0a" OR NOT size STREQUAL "000003e8000002bc" OR bytes LESS minPngBytes)
    message(FATAL_ERROR "${path}: not a 1000x700 PNG with content (${bytes} bytes, header ${head})")
  endif()
endforeach()

# CSV files: header plus at least the rows the quick plan produces.
foreach(pair "static_sag.csv;7" "error_vs_cost.csv;8" "stability_map.csv;6" "stability_meshes.csv;4"
             "extreme_cases.csv;7" "traj_meshless_b20_s0.8.csv;1000" "traj_meshless_gpu_b20_s0.8.csv;1000"
             "organ_static.csv;3")
  list(GET pair 0 csv)
  list(GET pair 1 minRows)
  mfem_csv_rows("${OUT}/${csv}" ${minRows} unused)
endforeach()

# The organ statics (experiment 6): the default formulation (c = 0.3, h = 2) leaves the hanging liver
# scene with no folded render tet and a sag of the right size (CalculiX: 14.63 mm; the seed's c = 0
# gives 18.8, the default 13.6). The error columns need ccx, which the tests do not.
file(STRINGS "${OUT}/organ_static.csv" organRow REGEX "^liver scene,meshless CPU,0.3,2,")
if(NOT organRow)
  message(FATAL_ERROR "${OUT}/organ_static.csv: no default row (liver scene, c = 0.3, h = 2)")
endif()
string(REPLACE "," ";" organCells "${organRow}")
list(GET organCells 4 organMaxU)
list(GET organCells 7 organInverted)
if(NOT organInverted EQUAL 0 OR organMaxU LESS 12 OR organMaxU GREATER 19)
  message(FATAL_ERROR "${OUT}/organ_static.csv: default liver row '${organRow}': expected 0 inverted tets, max |u| 12-19 mm")
endif()

# Sanity of the numbers: the FEM's static b20 sag is REFERENCE.md's 7.31 mm (the baseline's own
# tests pin it to 1e-3; 0.05 mm here only guards against the report reading the wrong column or mesh).
file(STRINGS "${OUT}/static_sag.csv" femRow REGEX "^corotated FEM,-,0,b20,")
string(REPLACE "," ";" femCells "${femRow}")
list(GET femCells 5 femSag)
if(femSag LESS 7.26 OR femSag GREATER 7.36)
  message(FATAL_ERROR "${OUT}/static_sag.csv: FEM b20 sag ${femSag} mm, REFERENCE.md says 7.31")
endif()
file(STRINGS "${OUT}/static_sag.csv" meshlessRows REGEX "^meshless CPU,")
foreach(row ${meshlessRows})
  string(REPLACE "," ";" cells "${row}")
  list(GET cells 5 sag)
  list(GET cells 10 converged)
  # A settled meshless beam sags within a factor 2 of CalculiX's 14.7 mm (b20 is ~30% soft).
  if(NOT converged EQUAL 1 OR sag LESS 7.3 OR sag GREATER 29.4)
    message(FATAL_ERROR "${OUT}/static_sag.csv: implausible meshless row '${row}'")
  endif()
endforeach()

# The GPU rows: the float32 GPU solver must reproduce the double CPU reference on b20 (same settings).
# Sags are written with 6 significant digits and no exponent (mm), so they are compared as integer
# nanometres (CMake's math() has no floating point).
function(to_nanometres value out)
  if(NOT value MATCHES "^(-?)([0-9]+)([.]([0-9]*))?$")
    message(FATAL_ERROR "${OUT}/static_sag.csv: sag '${value}' is not a plain decimal number of mm")
  endif()
  set(sign "${CMAKE_MATCH_1}")
  set(whole "${CMAKE_MATCH_2}")
  set(fraction "${CMAKE_MATCH_4}000000")
  string(SUBSTRING "${fraction}" 0 6 fraction)
  string(REGEX REPLACE "^0+([0-9])" "\\1" fraction "${fraction}")  # no leading zeros for math()
  math(EXPR nm "${whole} * 1000000 + ${fraction}")
  set(${out} "${sign}${nm}" PARENT_SCOPE)
endfunction()
file(STRINGS "${OUT}/static_sag.csv" gpuRow REGEX "^meshless GPU,normal,2,b20,")
file(STRINGS "${OUT}/static_sag.csv" cpuRow REGEX "^meshless CPU,normal,2,b20,")
if(NOT gpuRow OR NOT cpuRow)
  message(FATAL_ERROR "${OUT}/static_sag.csv: no 'meshless GPU' and 'meshless CPU' rows for b20, normal, h = 2")
endif()
string(REPLACE "," ";" gpuCells "${gpuRow}")
string(REPLACE "," ";" cpuCells "${cpuRow}")
list(GET gpuCells 5 gpuSag)
list(GET cpuCells 5 cpuSag)
list(GET gpuCells 10 gpuConverged)
to_nanometres("${gpuSag}" gpuNm)
to_nanometres("${cpuSag}" cpuNm)
# Measured ~1e-5 relative (float32 positions near 1 m; the two runs stop at the rest rule a frame
# apart); 1e-3 (~20 um here) still catches a wrong force, kernel or dt, which move the sag by percent.
set(maxGpuSagPerMille 1)
math(EXPR allowedNm "${cpuNm} * ${maxGpuSagPerMille} / 1000")
math(EXPR diffNm "${gpuNm} - ${cpuNm}")
if(diffNm LESS 0)
  math(EXPR diffNm "-${diffNm}")
endif()
if(NOT gpuConverged EQUAL 1 OR diffNm GREATER allowedNm)
  message(FATAL_ERROR "${OUT}/static_sag.csv: GPU b20 sag ${gpuSag} mm (converged ${gpuConverged}) vs CPU "
                      "${cpuSag} mm differs by ${diffNm} nm, more than ${allowedNm} nm (1e-3 relative)")
endif()
# Trajectories: each GPU row's max |u_z,GPU - u_z,CPU| / max |u_z,CPU| over 1 s (measured ~5e-5 over
# ~5e4 float32 substeps); 1e-3 catches a wrong dt or force while allowing float round-off to build up.
set(maxGpuTrajectoryDiff 0.001)
file(STRINGS "${OUT}/error_vs_cost.csv" gpuRuns REGEX "^meshless GPU,b20,")
list(LENGTH gpuRuns gpuRunCount)
if(gpuRunCount LESS 1)
  message(FATAL_ERROR "${OUT}/error_vs_cost.csv: no 'meshless GPU' row for b20")
endif()
foreach(row ${gpuRuns})
  string(REPLACE "," ";" cells "${row}")
  list(GET cells 7 finite)
  list(GET cells 11 diff)
  if(NOT finite EQUAL 1 OR NOT diff LESS maxGpuTrajectoryDiff)
    message(FATAL_ERROR "${OUT}/error_vs_cost.csv: GPU row '${row}' is not finite or differs from the CPU run by "
                        "${diff} (limit ${maxGpuTrajectoryDiff})")
  endif()
endforeach()
# The automatic dt against the measured largest stable dt (issue #11): every cell of the stability map
# and every real-mesh case within [0.5, 1] of it, and automatic substepping stable in every map cell.
foreach(pair "stability_map.csv;6" "stability_meshes.csv;8")
  list(GET pair 0 csv)
  list(GET pair 1 column)
  file(STRINGS "${OUT}/${csv}" rows)
  list(REMOVE_AT rows 0)
  foreach(row ${rows})
    string(REPLACE "," ";" cells "${row}")
    list(GET cells ${column} ratio)
    if(NOT ratio GREATER_EQUAL 0.5 OR NOT ratio LESS_EQUAL 1.0)
      message(FATAL_ERROR "${OUT}/${csv}: automatic / largest stable dt ${ratio} outside [0.5, 1] in '${row}'")
    endif()
    if(csv STREQUAL "stability_map.csv")
      list(GET cells 9 autoStable)
      if(NOT autoStable EQUAL 1)
        message(FATAL_ERROR "${OUT}/${csv}: automatic substepping unstable in '${row}'")
      endif()
    endif()
  endforeach()
endforeach()
string(FIND "${report}" "GPU check" gpuCheck)
string(FIND "${report}" "**GPU.**" gpuFinding)
if(gpuCheck EQUAL -1 OR gpuFinding EQUAL -1)
  message(FATAL_ERROR "${OUT}/REPORT.md: the GPU-against-CPU check of experiment 1 or 2 is missing")
endif()
message(STATUS "report outputs in ${OUT}: ${linkCount} figures, all CSV files present, GPU b20 sag within "
               "${diffNm} nm of the CPU's")
