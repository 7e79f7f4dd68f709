#!/usr/bin/env bash
# The main job: installs what is missing, builds, then runs the default teleoperation demo with
# the master station, mapper and slave station as separate processes over Fast DDS, and turns the
# recording into the report. Usage: deploy/demo.sh [OUT_DIR]   (default: out/demo)
set -euo pipefail
root="$(cd "$(dirname "$0")/.." && pwd)"
out="${1:-$root/out/demo}"
mkdir -p "$(dirname "$out")"
"$root/deploy/install_deps.sh"
"$root/deploy/build.sh"
# teleop-launch starts the run once more by itself if the stations are not ready in time (a
# stalled DDS Security handshake, docs/security.md "Known problems").
"$root/build/bin/teleop-launch" --scenario "$root/config/scenarios/demo.yaml" \
  --config "$root/config/deployments/local.yaml" --out "$out"
"$root/build/bin/teleop-report" "$out" --quiet
echo
sed -n '/## Tracking errors/,/## Constraints/p' "$out/report/summary.md" | sed '$d'
echo "Recordings (what crossed DDS): $out"
echo "Report: $out/report/summary.md and the figures in $out/report/"
