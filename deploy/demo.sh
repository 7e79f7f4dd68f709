#!/usr/bin/env bash
# The main job: installs what is missing, builds, then runs the default teleoperation demo with
# the master station, mapper and slave station as separate processes over Fast DDS, and turns the
# recording into the report. Usage: deploy/demo.sh [--view] [OUT_DIR]   (default: out/demo)
# --view: also start teleop-view (docs/viewer.md) on the demo's DDS domain and print the page's
# URL (TELEOP_VIEW_PORT, default 8765; TELEOP_VIEW_WAIT seconds to open it first, default 10).
set -euo pipefail
root="$(cd "$(dirname "$0")/.." && pwd)"
view=0
if [ "${1:-}" = "--view" ]; then
  view=1
  shift
fi
out="${1:-$root/out/demo}"
mkdir -p "$(dirname "$out")"
"$root/deploy/install_deps.sh"
"$root/deploy/build.sh"
if [ "$view" -eq 1 ]; then
  port="${TELEOP_VIEW_PORT:-8765}"
  "$root/build/bin/teleop-view" --config "$root/config/deployments/local.yaml" \
    --scenario "$root/config/scenarios/demo.yaml" --port "$port" &
  view_pid=$!
  trap 'kill -INT "$view_pid" 2>/dev/null || true; wait "$view_pid" 2>/dev/null || true' EXIT
  echo "[demo] watch it live: http://127.0.0.1:$port/ (starting in ${TELEOP_VIEW_WAIT:-10} s)"
  sleep "${TELEOP_VIEW_WAIT:-10}"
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
