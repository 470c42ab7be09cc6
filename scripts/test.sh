#!/usr/bin/env bash
# Builds meshless-fem and runs the whole test suite (works from any directory), then:
#   1. the GL-free tests again under AddressSanitizer + UndefinedBehaviorSanitizer (MFEM_SANITIZE=ON,
#      build dir <build>-asan): labels mesh, sim, fem, fuzz_regression, robustness;
#   2. every libFuzzer target (MFEM_FUZZ=ON with clang, build dir <build>-fuzz) for
#      $MFEM_FUZZ_SECONDS seconds each (default 30; two targets at a time: 11 targets, ~3 minutes).
# Extra arguments go to the main ctest. MFEM_TEST_QUICK=1 skips steps 1 and 2.
# Prints a summary; exits non-zero when any step failed.
set -uo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
jobs="$(nproc)"
declare -a summary
failed=0

step() {  # step NAME COMMAND...: runs the command, records its result and duration
  local name="$1" start=$SECONDS rc
  shift
  echo "=== $name" >&2
  "$@"
  rc=$?
  summary+=("$(printf '%-34s %-4s %4ss' "$name" "$([ $rc -eq 0 ] && echo ok || echo FAIL)" $((SECONDS - start)))")
  [ $rc -eq 0 ] || failed=1
  return $rc
}

main_suite() {
  local build
  build="$(bash "$root/scripts/build.sh")" || return 1
  ctest --test-dir "$build" --output-on-failure -j"$jobs" --timeout 900 "$@"
}

sanitized_suite() {
  local build="${MFEM_BUILD_DIR:-$root/build}-asan"
  cmake -S "$root" -B "$build" -DCMAKE_BUILD_TYPE=RelWithDebInfo -DMFEM_SANITIZE=ON >&2 || return 1
  cmake --build "$build" -j"$jobs" --target mfem_mesh_tests mfem_sim_tests mfem_fem_tests \
    mfem_fuzz_regression_tests mfem_robustness_tests >&2 || return 1
  ASAN_OPTIONS=detect_leaks=1:abort_on_error=1 UBSAN_OPTIONS=print_stacktrace=1:halt_on_error=1 \
    ctest --test-dir "$build" --output-on-failure -j"$jobs" --timeout 900 -L '^(mesh|sim|fem|fuzz_regression|robustness)$'
}

fuzz_smoke() {
  local build="${MFEM_BUILD_DIR:-$root/build}-fuzz"
  CC=clang CXX=clang++ cmake -S "$root" -B "$build" -DCMAKE_BUILD_TYPE=RelWithDebInfo -DMFEM_FUZZ=ON >&2 || return 1
  cmake --build "$build" -j"$jobs" --target mfem_fuzz_all >&2 || return 1
  # Two lanes in parallel (one per core): the targets alternate between them.
  local targets=() lane0=() lane1=() i=0 rc0 rc1
  for exe in "$build"/bin/fuzz_*; do targets+=("$(basename "$exe" | sed 's/^fuzz_//')"); done
  for t in "${targets[@]}"; do
    if [ $((i % 2)) -eq 0 ]; then lane0+=("$t"); else lane1+=("$t"); fi
    i=$((i + 1))
  done
  bash "$root/tests/fuzz/run_fuzzers.sh" "$build" "${MFEM_FUZZ_SECONDS:-30}" "${lane0[@]}" > "$build/lane0.md" &
  local pid0=$!
  bash "$root/tests/fuzz/run_fuzzers.sh" "$build" "${MFEM_FUZZ_SECONDS:-30}" "${lane1[@]}" > "$build/lane1.md"
  rc1=$?
  wait "$pid0"
  rc0=$?
  cat "$build/lane0.md"
  tail -n +3 "$build/lane1.md"
  [ $rc0 -eq 0 ] && [ $rc1 -eq 0 ]
}

step "build + ctest" main_suite "$@"
if [ "${MFEM_TEST_QUICK:-0}" != 1 ]; then
  step "ASan+UBSan ctest (GL-free labels)" sanitized_suite
  step "libFuzzer smoke (${MFEM_FUZZ_SECONDS:-30} s per target)" fuzz_smoke
fi
echo "=== summary"
printf '%s\n' "${summary[@]}"
[ $failed -eq 0 ] && echo "all steps passed" || echo "SOME STEPS FAILED"
exit $failed
