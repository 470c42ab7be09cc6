# The program's failure paths, through the real meshless-fem binary: located shader errors, scenes
# it cannot read, out-of-range parameters, and the documented exit codes (1 failed run, 2 usage).
mfem_add_tests(robustness_cli)
target_compile_definitions(mfem_robustness_cli_tests PRIVATE MFEM_APP_EXE="$<TARGET_FILE:meshless-fem>")
add_dependencies(mfem_robustness_cli_tests meshless-fem)
