#!/usr/bin/env bash
# The fuzz test of the test suite: builds the harnesses (tests/fuzz/build.sh) and runs each for a
# few seconds from its committed seed corpus, then replays the committed reproducers. Any crash,
# sanitizer report, leak, hang (> 10 s per input) or failed invariant fails the test.
# Usage: tests/fuzz/run_short.sh SOURCE_DIR FUZZ_BUILD_DIR [SECONDS_PER_HARNESS]
set -euo pipefail
if [ "${1:-}" = "--help" ] || [ $# -lt 2 ]; then
  echo "usage: $0 SOURCE_DIR FUZZ_BUILD_DIR [SECONDS_PER_HARNESS (default 8)]"
  [ "${1:-}" = "--help" ] && exit 0 || exit 2
fi
source_dir="$(cd "$1" && pwd)"
build_dir="$2"
seconds="${3:-8}"
fuzz_dir="$source_dir/tests/fuzz"
status=0
"$fuzz_dir/build.sh" "$source_dir" "$build_dir" >"$build_dir.build.log" 2>&1 || status=$?
if [ "$status" -eq 77 ]; then cat "$build_dir.build.log"; exit 77; fi
if [ "$status" -ne 0 ]; then tail -40 "$build_dir.build.log"; exit 1; fi
source "$fuzz_dir/sanitizer_env.sh"

failed=()
while read -r harness; do
  work="$build_dir/corpus-short/$harness"
  rm -rf "$work" && mkdir -p "$work" "$build_dir/artifacts"
  log="$build_dir/$harness.short.log"
  if "$build_dir/bin/$harness" -max_total_time="$seconds" -timeout=10 -rss_limit_mb=2048 -print_final_stats=1 \
       -artifact_prefix="$build_dir/artifacts/$harness-" "$work" "$fuzz_dir/corpus/$harness" >"$log" 2>&1; then
    echo "$harness: $(grep -o 'stat::number_of_executed_units: *[0-9]*' "$log" | grep -o '[0-9]*$') executions, no crash"
  else
    echo "$harness: FAILED (log $log)"; tail -30 "$log"; failed+=("$harness")
  fi
  if [ -d "$fuzz_dir/crashes/$harness" ]; then
    for input in "$fuzz_dir/crashes/$harness"/*; do
      [ -f "$input" ] || continue
      if ! "$build_dir/bin/$harness" "$input" >"$log.replay" 2>&1; then
        echo "$harness: reproducer $(basename "$input") FAILED"; tail -20 "$log.replay"; failed+=("$harness")
      fi
    done
  fi
done <"$fuzz_dir/harnesses.txt"
[ ${#failed[@]} -eq 0 ] || { echo "failed: ${failed[*]}"; exit 1; }
