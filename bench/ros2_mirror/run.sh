#!/bin/bash
# What the ROS 2 mirror costs the control path (docs/ros2.md): the demo run RUNS times without the
# mirror and RUNS times with teleop-ros2-mirror beside it and a Cyclone DDS subscriber (a ROS 2
# tool stand-in) reading every mirrored topic, alternately, on the secured local deployment. Per
# run: the end-to-end latency (master sample -> slave joint state, latency.csv) p50 / p99 / max and
# the samples lost (teleop-report). Writes bench/results/ros2_mirror.json and prints a table.
# Usage: bench/ros2_mirror/run.sh [RUNS per case, default 5]   (BUILD_DIR, default build/)
set -euo pipefail
here=$(cd "$(dirname "$0")" && pwd)
source_dir=$(cd "$here/../.." && pwd)
build=${BUILD_DIR:-$source_dir/build}
runs=${1:-5}
[[ "$runs" =~ ^[1-9][0-9]*$ ]] || { echo "usage: bench/ros2_mirror/run.sh [RUNS >= 1]" >&2; exit 2; }
for tool in teleop-launch teleop-ros2-mirror cyclone-ros2-subscriber teleop-report; do
  [ -x "$build/bin/$tool" ] || { echo "no $build/bin/$tool: build first (deploy/build.sh; Cyclone: cyclonedds-dev)" >&2; exit 1; }
done
domain=${TELEOP_BENCH_DOMAIN:-170}
ros_domain=$((domain + 1))
export TELEOP_PKI_DIR=${TELEOP_PKI_DIR:-$build/pki/local}
out=$source_dir/bench/results/ros2_mirror.json
work=$(mktemp -d)
pids=()
cleanup() {
  for pid in "${pids[@]}"; do kill -INT "$pid" 2>/dev/null || true; done
  for pid in "${pids[@]}"; do wait "$pid" 2>/dev/null || true; done
  rm -rf "$work"
}
trap cleanup EXIT
topics=(rt/teleop/master/joint_states=sensor_msgs/JointState rt/teleop/slave/joint_states=sensor_msgs/JointState
        rt/teleop/master/ee_pose=geometry_msgs/PoseStamped rt/teleop/slave/ee_pose=geometry_msgs/PoseStamped
        rt/teleop/slave/target_pose=geometry_msgs/PoseStamped rt/teleop/slave/target_twist=geometry_msgs/TwistStamped
        rt/tf=tf2_msgs/TFMessage rt/diagnostics=diagnostic_msgs/DiagnosticArray)
for i in $(seq 1 "$runs"); do
  for mirror in off on; do
    run=$work/$mirror-$i
    echo "run $i/$runs, mirror $mirror" >&2
    pids=()
    if [ "$mirror" = on ]; then
      "$build/bin/teleop-ros2-mirror" --domain-id "$domain" --ros-domain-id "$ros_domain" > "$work/mirror-$i.out" 2>&1 &
      pids+=($!)
      "$build/bin/cyclone-ros2-subscriber" --domain "$ros_domain" --duration 600 --out /dev/null "${topics[@]}" \
        > "$work/subscriber-$i.out" 2>&1 &
      pids+=($!)
      sleep 1
    fi
    "$build/bin/teleop-launch" --scenario "$source_dir/config/scenarios/demo.yaml" --domain-id "$domain" \
      --out "$run" > "$run.launch" 2>&1
    cleanup_pids=("${pids[@]}")
    for pid in "${cleanup_pids[@]}"; do kill -INT "$pid" 2>/dev/null || true; wait "$pid" 2>/dev/null || true; done
    pids=()
    # An "on" run whose mirror republished nothing would measure "off": refused.
    if [ "$mirror" = on ] && ! grep -q "republished [1-9][0-9]* master and [1-9][0-9]* slave joint states" "$work/mirror-$i.out"; then
      echo "run $i: the mirror republished nothing: $(cat "$work/mirror-$i.out")" >&2
      exit 1
    fi
    "$build/bin/teleop-report" "$run" --no-figures --quiet
  done
done
/usr/bin/python3 - "$out" "$runs" "$work" <<'PY'
import datetime, json, os, platform, statistics, subprocess, sys
out, runs, work = sys.argv[1], int(sys.argv[2]), sys.argv[3]
cases = {"off": [], "on": []}
for mirror in cases:
    for i in range(1, runs + 1):
        s = json.load(open(os.path.join(work, f"{mirror}-{i}", "report", "summary.json")))
        c = s["counts"]
        cases[mirror].append({"p50_ms": s["latency"]["p50_ms"], "p99_ms": s["latency"]["p99_ms"],
                              "max_ms": s["latency"]["max_ms"], "samples": s["latency"]["samples"],
                              "lost": c["master_lost"] + c["slave_lost"] + c["commands_lost"]})
cpu = next((l.split(":", 1)[1].strip() for l in open("/proc/cpuinfo") if l.startswith("model name")), "?")
result = {"date": datetime.datetime.utcnow().strftime("%Y-%m-%d %H:%M UTC"), "host": platform.node(),
          "cpu": f"{os.cpu_count()} x {cpu}", "kernel": platform.release(),
          "command": f"bench/ros2_mirror/run.sh {runs}", "runs": cases}
json.dump(result, open(out, "w"), indent=2)
print("| mirror | runs | e2e p50 (median of runs) | p99 (median) | p99 (worst run) | max (worst run) | samples lost |")
print("|---|---|---|---|---|---|---|")
for mirror, rs in cases.items():
    print("| %s | %d | %.3f ms | %.3f ms | %.3f ms | %.3f ms | %d |" % (
        mirror, len(rs), statistics.median(r["p50_ms"] for r in rs), statistics.median(r["p99_ms"] for r in rs),
        max(r["p99_ms"] for r in rs), max(r["max_ms"] for r in rs), sum(r["lost"] for r in rs)))
print(f"written to {out}")
PY
