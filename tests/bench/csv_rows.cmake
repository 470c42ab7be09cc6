# mfem_csv_rows(FILE MIN_ROWS OUT_VAR): fails naming FILE when it is missing or has fewer than
# MIN_ROWS data rows under its header; OUT_VAR gets the data rows (a list of lines). Shared by
# check_report.cmake and check_gpu_report.cmake.
function(mfem_csv_rows file minRows outVar)
  if(NOT EXISTS "${file}")
    message(FATAL_ERROR "${file}: missing")
  endif()
  file(STRINGS "${file}" lines)
  list(LENGTH lines count)
  math(EXPR rows "${count} - 1")
  if(rows LESS minRows)
    message(FATAL_ERROR "${file}: ${rows} data rows, expected at least ${minRows}")
  endif()
  list(REMOVE_AT lines 0)
  set(${outVar} "${lines}" PARENT_SCOPE)
endfunction()
