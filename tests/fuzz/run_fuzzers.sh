#!/usr/bin/env bash
# Runs libFuzzer targets built with MFEM_FUZZ=ON, one after another, and prints one summary row each.
#   run_fuzzers.sh <build-dir> <seconds-per-target> [reader...]   (default: every fuzz_* in <build-dir>/bin)
# Corpus: <build-dir>/tests/fuzz/corpus/<reader>/ (grows as the fuzzer finds new coverage).
# Findings (crash-*, timeout-*, oom-*, leak-*): <build-dir>/tests/fuzz/artifacts/<reader>/; log: .../logs/<reader>.log.
# An input that runs over 10 s is a hang; over 2 GiB of RSS is an out-of-memory finding.
# Exit status: 1 if any target produced a finding, else 0.
set -uo pipefail
build="$1"
seconds="$2"
shift 2
readers=("$@")
if [ ${#readers[@]} -eq 0 ]; then
  for exe in "$build"/bin/fuzz_*; do readers+=("$(basename "$exe" | sed 's/^fuzz_//')"); done
fi
work="$build/tests/fuzz"
failed=0
printf '| reader | seconds | executions | corpus files | findings |\n|---|---|---|---|---|\n'
for r in "${readers[@]}"; do
  mkdir -p "$work/corpus/$r" "$work/artifacts/$r" "$work/logs"
  log="$work/logs/$r.log"
  "$build/bin/fuzz_$r" "$work/corpus/$r" -max_total_time="$seconds" -timeout=10 -rss_limit_mb=2048 \
    -max_len=65536 -print_final_stats=1 -artifact_prefix="$work/artifacts/$r/" >"$log" 2>&1
  runs="$(sed -n 's/^stat::number_of_executed_units: *//p' "$log" | tail -1)"
  files="$(find "$work/corpus/$r" -type f | wc -l)"
  findings="$(find "$work/artifacts/$r" -type f | wc -l)"
  printf '| %s | %s | %s | %s | %s |\n' "$r" "$seconds" "${runs:-?}" "$files" "$findings"
  if [ "$findings" -ne 0 ] || [ -z "$runs" ]; then
    failed=1
    echo "   fuzz_$r: see $log and $work/artifacts/$r/" >&2
  fi
done
exit $failed
