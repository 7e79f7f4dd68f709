#!/usr/bin/env bash
# The documented long fuzz run (docs/fuzzing.md): builds the harnesses and runs each for RUNS
# executions (default 1e6) from its seed corpus, keeping the grown corpus in
# FUZZ_BUILD_DIR/corpus-long/<harness>, and prints one result row per harness:
#   harness | executions | seconds | exec/s | corpus files | corpus bytes | crashes
# Crashing inputs are left as FUZZ_BUILD_DIR/artifacts/<harness>-crash-*.
# Usage: tests/fuzz/run_long.sh SOURCE_DIR FUZZ_BUILD_DIR [RUNS]
# Environment: TELEOP_FUZZ_HARNESSES="a b" runs only those (e.g. two shells, one per core);
# TELEOP_FUZZ_SKIP_BUILD=1 uses the harnesses already built.
set -uo pipefail
source "$(dirname "${BASH_SOURCE[0]}")/fuzz_common.sh"
fuzz_dirs " [RUNS (default 1000000)]" "" "$@"
runs="${3:-1000000}"
if [ -z "${TELEOP_FUZZ_SKIP_BUILD:-}" ]; then
  build_harnesses || exit $?
fi
harnesses="${TELEOP_FUZZ_HARNESSES:-$(cat "$fuzz_dir/harnesses.txt")}"
source "$fuzz_dir/sanitizer_env.sh"

echo "| harness | executions | seconds | exec/s | corpus files | corpus bytes | crashes |"
echo "|---|---|---|---|---|---|---|"
overall=0
while read -r harness; do
  work="$build_dir/corpus-long/$harness"
  log="$build_dir/$harness.long.log"
  start=$(date +%s)
  fuzz_harness "$harness" "$work" "$log" -runs="$runs"
  result=$?
  seconds=$(( $(date +%s) - start ))
  executions=$(fuzz_stat number_of_executed_units "$log" || echo "?")
  rate=$(fuzz_stat average_exec_per_sec "$log" || echo "?")
  files=$(find "$work" -type f | wc -l)
  bytes=$(du -sb "$work" | cut -f1)
  crashes=$(find "$build_dir/artifacts" -name "$harness-*" -type f | wc -l)
  [ "$result" -eq 0 ] || overall=1
  echo "| $harness | $executions | $seconds | $rate | $files | $bytes | $crashes$([ "$result" -eq 0 ] || echo " (exit $result, $log)") |"
done < <(printf '%s\n' $harnesses)
exit "$overall"
