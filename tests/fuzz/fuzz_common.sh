# Sourced by build.sh, run_short.sh and run_long.sh: what each of them does the same way.

# fuzz_dirs USAGE_TAIL MAX_ARGS "$@": --help or a wrong argument count prints the usage line
# ("usage: SCRIPT SOURCE_DIR FUZZ_BUILD_DIR" + USAGE_TAIL) and exits (0 for --help, else 2);
# MAX_ARGS "" takes any count from 2. Sets source_dir (absolute), build_dir and fuzz_dir.
fuzz_dirs() {
  local usage_tail="$1" max_args="$2"
  shift 2
  if [ "${1:-}" = "--help" ] || [ $# -lt 2 ] || { [ -n "$max_args" ] && [ $# -gt "$max_args" ]; }; then
    echo "usage: $0 SOURCE_DIR FUZZ_BUILD_DIR$usage_tail"
    [ "${1:-}" = "--help" ] && exit 0 || exit 2
  fi
  source_dir="$(cd "$1" && pwd)"
  build_dir="$2"
  fuzz_dir="$source_dir/tests/fuzz"
}

# build_harnesses: build.sh into build_dir, its output in build_dir.build.log. On failure prints
# the log (its last 40 lines) and returns build.sh's status (77: no clang-14, the log says so).
build_harnesses() {
  local status=0
  "$fuzz_dir/build.sh" "$source_dir" "$build_dir" >"$build_dir.build.log" 2>&1 || status=$?
  if [ "$status" -eq 77 ]; then
    cat "$build_dir.build.log"
  elif [ "$status" -ne 0 ]; then
    tail -40 "$build_dir.build.log"
  fi
  return "$status"
}

# fuzz_harness HARNESS CORPUS LOG [libFuzzer options]: runs HARNESS from its committed seed corpus,
# new inputs into CORPUS, crashing inputs as build_dir/artifacts/HARNESS-*, output in LOG.
# Returns the harness's exit status.
fuzz_harness() {
  local harness="$1" corpus="$2" log="$3"
  shift 3
  mkdir -p "$corpus" "$build_dir/artifacts"
  "$build_dir/bin/$harness" "$@" -timeout=10 -rss_limit_mb=2048 -print_final_stats=1 \
    -artifact_prefix="$build_dir/artifacts/$harness-" "$corpus" "$fuzz_dir/corpus/$harness" >"$log" 2>&1
}

# fuzz_stat NAME LOG: the number of libFuzzer's final stat::NAME in LOG (fails when it has none).
fuzz_stat() {
  grep -o "stat::$1: *[0-9]*" "$2" | grep -o '[0-9]*$'
}
