#!/usr/bin/env bash
# One ctest case over network namespaces (tests/netns/CMakeLists.txt):
#   netns_run_test.sh SOURCE_DIR BIN_DIR OUT_DIR [run.sh options] -- [check_run.py options]
# Runs deploy/netns/run.sh into OUT_DIR (emptied first), then tests/netns/check_run.py on it.
# Exits 77 (ctest SKIP_RETURN_CODE) when run.sh skips: not root, no network namespaces, or
# --impairment netem on a kernel without netem.
set -uo pipefail
source_dir="$1" bin_dir="$2" out="$3"
shift 3
run_args=()
while (($#)) && [[ "$1" != -- ]]; do run_args+=("$1"); shift; done
(($#)) && shift
rm -rf "$out"
"$source_dir/deploy/netns/run.sh" --bin-dir "$bin_dir" --out "$out" "${run_args[@]}"
rc=$?
if ((rc == 77)); then
  echo "SKIPPED: deploy/netns/run.sh could not run this case (see its message above)"
  exit 77
fi
if ((rc != 0)); then
  echo "FAILED: deploy/netns/run.sh exited with $rc; logs in $out"
  for log in "$out"/*.log; do [[ -f "$log" ]] && { echo "--- $log"; tail -n 15 "$log"; }; done
  exit 1
fi
/usr/bin/python3 "$source_dir/tests/netns/check_run.py" "$out" "$@"
