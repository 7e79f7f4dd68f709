#!/bin/bash
# The driver thread's jitter at 1 kHz (docs/benchmarks_driver.md): teleop-driver-jitter with the
# kinematic Titan, normal scheduling and SCHED_FIFO (priority 80, memory locked), each idle and
# beside one CPU hog per core. Writes bench/results/driver_jitter.json (one entry per case) and
# prints a table. Usage: bench/driver_jitter/run.sh [SECONDS per case, default 30]
# Needs a build (BUILD_DIR, default build/) with teleop-driver-jitter; SCHED_FIFO needs root or
# CAP_SYS_NICE (the tool says so when it was not applied).
set -euo pipefail
here=$(cd "$(dirname "$0")" && pwd)
source_dir=$(cd "$here/../.." && pwd)
build=${BUILD_DIR:-$source_dir/build}
seconds=${1:-30}
tool=$build/bin/teleop-driver-jitter
[ -x "$tool" ] || { echo "no $tool: build first (cmake --build build)" >&2; exit 1; }
cores=$(nproc)
out=$source_dir/bench/results/driver_jitter.json
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
i=0
for rt in normal fifo; do
  for load in 0 "$cores"; do
    i=$((i + 1))
    args=(--robot "$source_dir/config/robots/titan.yaml" --rate-hz 1000 --seconds "$seconds" --load "$load"
          --json "$work/$i.json")
    [ "$rt" = fifo ] && args+=(--priority 80 --lock-memory)
    echo "case $i/4: $rt scheduling, $load load threads, $seconds s" >&2
    "$tool" "${args[@]}"
  done
done
/usr/bin/python3 - "$out" "$work"/*.json <<'PY'
import json, sys, datetime, platform
cases = [json.load(open(p)) for p in sys.argv[2:]]
result = {"date": datetime.datetime.utcnow().strftime("%Y-%m-%d %H:%M UTC"), "host": platform.node(),
          "command": "bench/driver_jitter/run.sh", "cases": cases}
json.dump(result, open(sys.argv[1], "w"), indent=2)
print("| scheduling | load threads | cycles | late p50 | p99 | p99.9 | max | periods missed | warnings |")
print("|---|---|---|---|---|---|---|---|---|")
for c in cases:
    rt = "SCHED_FIFO %d, mlockall" % c["priority"] if c["priority"] else "normal"
    print("| %s | %d | %d | <= %.0f us | <= %.0f us | <= %.0f us | %.1f us | %d | %s |" % (
        rt, c["load_threads"], c["cycles"], c["late_p50_us_at_most"], c["late_p99_us_at_most"],
        c["late_p999_us_at_most"], c["late_max_us"], c["missed_periods"], "; ".join(c["warnings"]) or "-"))
PY
echo "written: $out" >&2
