# cmake -DBENCH=<meshless-bench> -DOUT=<dir> [-DCHECK_ONLY=1] -P check_report.cmake
# Runs the quick report into OUT (emptied first; CHECK_ONLY=1 checks an existing OUT instead) and
# fails with a message naming the file and the reason when an output is missing, empty, malformed or
# trivially small.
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
foreach(pair "static_sag.csv;6" "error_vs_cost.csv;6" "stability_map.csv;6" "extreme_cases.csv;7"
             "traj_meshless_b20_C0.3.csv;1000")
  list(GET pair 0 csv)
  list(GET pair 1 minRows)
  if(NOT EXISTS "${OUT}/${csv}")
    message(FATAL_ERROR "${OUT}/${csv}: missing")
  endif()
  file(STRINGS "${OUT}/${csv}" lines)
  list(LENGTH lines count)
  math(EXPR rows "${count} - 1")
  if(rows LESS minRows)
    message(FATAL_ERROR "${OUT}/${csv}: ${rows} data rows, expected at least ${minRows}")
  endif()
endforeach()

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
message(STATUS "report outputs in ${OUT}: ${linkCount} figures, all CSV files present")
