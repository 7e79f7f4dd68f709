#!/usr/bin/env bash
# The main job: installs what is missing, builds, then runs the default teleoperation demo with
# the master station, mapper and slave station as separate processes over Fast DDS, and turns the
# recording into the report. Usage: deploy/demo.sh [--view] [--ros2-mirror] [OUT_DIR]   (default: out/demo)
# --view: also start teleop-view (docs/viewer.md) on the demo's DDS domain and print the page's
# URL (TELEOP_VIEW_PORT, default 8765; TELEOP_VIEW_WAIT seconds to open it first, default 10).
# --ros2-mirror: also run teleop-ros2-mirror (docs/ros2.md), so that ROS 2 tools on this network
# see the run on ROS_DOMAIN_ID TELEOP_ROS2_DOMAIN (default: local.yaml's ros2_mirror.domain_id): rviz2, ros2 topic echo /teleop/slave/joint_states.
set -euo pipefail
root="$(cd "$(dirname "$0")/.." && pwd)"
view=0
mirror=0
while [ $# -gt 0 ]; do
  case "$1" in
    --view) view=1; shift ;;
    --ros2-mirror) mirror=1; shift ;;
    -h|--help) sed -n '2,8p' "$0" | sed 's/^# \{0,1\}//'; exit 0 ;;
    --*) echo "demo.sh: unknown option '$1' (--view, --ros2-mirror)" >&2; exit 2 ;;
    *) break ;;
  esac
done
out="${1:-$root/out/demo}"
mkdir -p "$(dirname "$out")"
"$root/deploy/install_deps.sh"
"$root/deploy/build.sh"
# The viewer and the mirror run beside the demo and stop with it.
pids=()
cleanup() {
  for pid in "${pids[@]}"; do kill -INT "$pid" 2>/dev/null || true; done
  for pid in "${pids[@]}"; do wait "$pid" 2>/dev/null || true; done
}
trap cleanup EXIT
if [ "$view" -eq 1 ]; then
  port="${TELEOP_VIEW_PORT:-8765}"
  "$root/build/bin/teleop-view" --config "$root/config/deployments/local.yaml" \
    --scenario "$root/config/scenarios/demo.yaml" --port "$port" &
  pids+=($!)
  echo "[demo] watch it live: http://127.0.0.1:$port/ (starting in ${TELEOP_VIEW_WAIT:-10} s)"
  sleep "${TELEOP_VIEW_WAIT:-10}"
fi
if [ "$mirror" -eq 1 ]; then
  # The ROS 2 side's domain: TELEOP_ROS2_DOMAIN if set, else the deployment's ros2_mirror.domain_id.
  mirror_args=()
  ros_domain="local.yaml's ros2_mirror.domain_id"
  if [ -n "${TELEOP_ROS2_DOMAIN:-}" ]; then
    mirror_args+=(--ros-domain-id "$TELEOP_ROS2_DOMAIN")
    ros_domain="$TELEOP_ROS2_DOMAIN"
  fi
  "$root/build/bin/teleop-ros2-mirror" --config "$root/config/deployments/local.yaml" ${mirror_args[@]+"${mirror_args[@]}"} &
  pids+=($!)
  echo "[demo] ROS 2 mirror on ROS_DOMAIN_ID $ros_domain: ros2 topic list; rviz2 (docs/ros2.md)"
fi
# teleop-launch starts the run again by itself if the stations are not ready in time (a
# stalled DDS Security handshake, docs/security.md "Known problems").
"$root/build/bin/teleop-launch" --scenario "$root/config/scenarios/demo.yaml" \
  --config "$root/config/deployments/local.yaml" --out "$out"
"$root/build/bin/teleop-report" "$out" --quiet
echo
sed -n '/## Tracking errors/,/## Constraints/p' "$out/report/summary.md" | sed '$d'
echo "Recordings (what crossed DDS): $out"
echo "Report: $out/report/summary.md and the figures in $out/report/"
if [ "$view" -eq 1 ]; then
  echo "Replay it: build/bin/teleop-view --replay $out"
fi
