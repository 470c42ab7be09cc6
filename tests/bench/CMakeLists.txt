# The evidence report end to end: `meshless-bench report OUTDIR --quick` into the build tree, then
# check_report.cmake checks that every output exists and is non-trivial (CI size: ~2 min on 2 cores).
add_test(NAME Bench.ReportQuickWritesEveryOutput
  COMMAND ${CMAKE_COMMAND} -DBENCH=$<TARGET_FILE:meshless-bench> -DOUT=${CMAKE_CURRENT_BINARY_DIR}/report_quick
          -P ${CMAKE_CURRENT_SOURCE_DIR}/check_report.cmake)
set_tests_properties(Bench.ReportQuickWritesEveryOutput PROPERTIES TIMEOUT 600 LABELS bench
  ENVIRONMENT "MFEM_SHARED_DATA=${MFEM_SHARED_DATA_DIR}")
