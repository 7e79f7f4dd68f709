#!/usr/bin/env bash
# The fuzz test of the test suite: builds the harnesses (tests/fuzz/build.sh) and runs each for a
# few seconds from its committed seed corpus, then replays the committed reproducers. Any crash,
# sanitizer report, leak, hang (> 10 s per input) or failed invariant fails the test.
# Usage: tests/fuzz/run_short.sh SOURCE_DIR FUZZ_BUILD_DIR [SECONDS_PER_HARNESS]
set -euo pipefail
source "$(dirname "${BASH_SOURCE[0]}")/fuzz_common.sh"
fuzz_dirs " [SECONDS_PER_HARNESS (default 8)]" "" "$@"
seconds="${3:-8}"
status=0
build_harnesses || status=$?
if [ "$status" -eq 77 ]; then exit 77; fi
if [ "$status" -ne 0 ]; then exit 1; fi
source "$fuzz_dir/sanitizer_env.sh"

failed=()
while read -r harness; do
  work="$build_dir/corpus-short/$harness"
  rm -rf "$work"
  log="$build_dir/$harness.short.log"
  if fuzz_harness "$harness" "$work" "$log" -max_total_time="$seconds"; then
    echo "$harness: $(fuzz_stat number_of_executed_units "$log") executions, no crash"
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
