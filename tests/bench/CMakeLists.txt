# The evidence report end to end: `meshless-bench report OUTDIR --quick` into the build tree, then
# check_report.cmake checks that every output exists and is non-trivial (CI size: ~2 min on 2 cores).
add_test(NAME Bench.ReportQuickWritesEveryOutput
  COMMAND ${CMAKE_COMMAND} -DBENCH=$<TARGET_FILE:meshless-bench> -DOUT=${CMAKE_CURRENT_BINARY_DIR}/report_quick
          -P ${CMAKE_CURRENT_SOURCE_DIR}/check_report.cmake)
set_tests_properties(Bench.ReportQuickWritesEveryOutput PROPERTIES TIMEOUT 600 LABELS bench
  ENVIRONMENT "MFEM_SHARED_DATA=${MFEM_SHARED_DATA_DIR}")

# The GPU evidence's measuring code at its --quick size (scripts/gpu-evidence.sh runs the same command
# after a Release build and the GL tests); check_gpu_report.cmake checks every table and CSV.
add_test(NAME Bench.GpuEvidenceQuick
  COMMAND ${CMAKE_COMMAND} -DBENCH=$<TARGET_FILE:meshless-bench> -DOUT=${CMAKE_CURRENT_BINARY_DIR}/gpu_quick
          -P ${CMAKE_CURRENT_SOURCE_DIR}/check_gpu_report.cmake)
set_tests_properties(Bench.GpuEvidenceQuick PROPERTIES TIMEOUT 300 LABELS bench
  ENVIRONMENT "MFEM_SHARED_DATA=${MFEM_SHARED_DATA_DIR}")
