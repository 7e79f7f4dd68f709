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
if [ "${1:-}" = "--help" ] || [ $# -lt 2 ]; then
  echo "usage: $0 SOURCE_DIR FUZZ_BUILD_DIR [RUNS (default 1000000)]"
  [ "${1:-}" = "--help" ] && exit 0 || exit 2
fi
source_dir="$(cd "$1" && pwd)"
build_dir="$2"
runs="${3:-1000000}"
fuzz_dir="$source_dir/tests/fuzz"
if [ -z "${TELEOP_FUZZ_SKIP_BUILD:-}" ]; then
  "$fuzz_dir/build.sh" "$source_dir" "$build_dir" >"$build_dir.build.log" 2>&1
  status=$?
  [ "$status" -eq 0 ] || { tail -40 "$build_dir.build.log"; exit "$status"; }
fi
harnesses="${TELEOP_FUZZ_HARNESSES:-$(cat "$fuzz_dir/harnesses.txt")}"
source "$fuzz_dir/sanitizer_env.sh"

echo "| harness | executions | seconds | exec/s | corpus files | corpus bytes | crashes |"
echo "|---|---|---|---|---|---|---|"
overall=0
while read -r harness; do
  work="$build_dir/corpus-long/$harness"
  mkdir -p "$work" "$build_dir/artifacts"
  log="$build_dir/$harness.long.log"
  start=$(date +%s)
  "$build_dir/bin/$harness" -runs="$runs" -timeout=10 -rss_limit_mb=2048 -print_final_stats=1 \
    -artifact_prefix="$build_dir/artifacts/$harness-" "$work" "$fuzz_dir/corpus/$harness" >"$log" 2>&1
  result=$?
  seconds=$(( $(date +%s) - start ))
  executions=$(grep -o 'stat::number_of_executed_units: *[0-9]*' "$log" | grep -o '[0-9]*$' || echo "?")
  rate=$(grep -o 'stat::average_exec_per_sec: *[0-9]*' "$log" | grep -o '[0-9]*$' || echo "?")
  files=$(find "$work" -type f | wc -l)
  bytes=$(du -sb "$work" | cut -f1)
  crashes=$(find "$build_dir/artifacts" -name "$harness-*" -type f | wc -l)
  [ "$result" -eq 0 ] || overall=1
  echo "| $harness | $executions | $seconds | $rate | $files | $bytes | $crashes$([ "$result" -eq 0 ] || echo " (exit $result, $log)") |"
done < <(printf '%s\n' $harnesses)
exit "$overall"
