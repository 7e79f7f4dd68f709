#!/usr/bin/env bash
# Builds the benchmarks in Release (build-release/, -DTELEOP_BUILD_BENCHMARKS=ON), runs them and
# writes bench/results/: kinematics.json (Google Benchmark JSON), latest.json and latest.md.
# Usage: bench/run.sh [extra Google Benchmark flags, e.g. --benchmark_filter=titan]
# Environment: BUILD_DIR (default <repo>/build-release), JOBS (default 2), REPETITIONS (default 5),
# LATENCY_BUILD_DIR (the latency part's build tree, default <repo>/build-latency).
#
# To add a part (e.g. the end-to-end latency): write a run_<part> function that produces
# "$RESULTS/<part>.json", call it in main below, and pass it to summarize with
# --part <part>="$RESULTS/<part>.json". latest.json already has a "latency": null slot.
set -euo pipefail
if [[ "${1:-}" == "-h" || "${1:-}" == "--help" ]]; then
  sed -n '2,/^set -euo/p' "${BASH_SOURCE[0]}" | sed '$d' | sed 's/^# \{0,1\}//'
  exit 0
fi

ROOT="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
BUILD_DIR="${BUILD_DIR:-$ROOT/build-release}"
RESULTS="$ROOT/bench/results"
JOBS="${JOBS:-2}"
REPETITIONS="${REPETITIONS:-5}"
PYTHON=/usr/bin/python3   # Debian's interpreter (the first python3 on PATH may be another one)
BENCH_BIN=""
SUMMARY_PARTS=()

configure_and_build() {
  if grep -Eq 'add_subdirectory\(\s*bench' "$ROOT/CMakeLists.txt"; then
    cmake -S "$ROOT" -B "$BUILD_DIR" -DCMAKE_BUILD_TYPE=Release -DTELEOP_BUILD_BENCHMARKS=ON >/dev/null
    BENCH_BIN="$BUILD_DIR/bin/teleop_kinematics_bench"
  else
    # The top-level CMakeLists.txt does not (yet) add bench/: build bench/ as its own project.
    echo "run.sh: top-level CMakeLists.txt has no add_subdirectory(bench); building bench/ standalone" >&2
    cmake -S "$ROOT/bench" -B "$BUILD_DIR/bench-standalone" -DCMAKE_BUILD_TYPE=Release >/dev/null
    BENCH_BIN="$BUILD_DIR/bench-standalone/bin/teleop_kinematics_bench"
  fi
  cmake --build "$(dirname "$(dirname "$BENCH_BIN")")" --target teleop_kinematics_bench -j "$JOBS"
}

run_kinematics() {
  # The binary checks FK/Jacobian agreement with KDL first and exits 1 without timing on a mismatch.
  "$BENCH_BIN" --benchmark_format=json --benchmark_repetitions="$REPETITIONS" \
    --benchmark_report_aggregates_only=true "$@" >"$RESULTS/kinematics.json.tmp"
  mv "$RESULTS/kinematics.json.tmp" "$RESULTS/kinematics.json"
}

summarize() {
  "$PYTHON" "$ROOT/bench/summarize.py" --kinematics "$RESULTS/kinematics.json" \
    --command "bench/run.sh${*:+ $*}" ${SUMMARY_PARTS[@]+"${SUMMARY_PARTS[@]}"} \
    --out-json "$RESULTS/latest.json" --out-md "$RESULTS/latest.md"
  echo "run.sh: wrote $RESULTS/latest.json and $RESULTS/latest.md" >&2
}

main() {
  mkdir -p "$RESULTS"
  configure_and_build
  run_kinematics "$@"
  # End-to-end latency and rate against raw Fast DDS (bench/latency, about 20 minutes;
  # TELEOP_BENCH_QUICK=1 passes --quick for a short run).
  # Its own build tree: run_latency.sh reads BUILD_DIR too, for a tree of another source folder.
  BUILD_DIR="${LATENCY_BUILD_DIR:-$ROOT/build-latency}" "$ROOT/bench/latency/run_latency.sh" ${TELEOP_BENCH_QUICK:+--quick}
  SUMMARY_PARTS+=(--part latency="$RESULTS/latency.json")
  summarize "$@"
}

main "$@"
