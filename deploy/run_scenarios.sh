#!/usr/bin/env bash
# Runs every chapter 6 scenario end to end (teleop-launch + teleop-report) and prints the table
# of measured tracking errors next to the seed's figures (docs/results.md holds the last one).
# Usage: deploy/run_scenarios.sh [OUT_DIR]   (default out/scenarios). Needs a build (deploy/build.sh).
set -euo pipefail
root="$(cd "$(dirname "$0")/.." && pwd)"
out="${1:-$root/out/scenarios}"
mkdir -p "$out"
runs=()
for scenario in jla_plus_y jla_minus_x obstacle_plus_z obstacle_plus_y jvlc_plus_z jvlc_plus_x \
                titan_dls_plus_z titan_dls_xz demo; do
  echo "== $scenario" >&2
  "$root/build/bin/teleop-launch" --scenario "$root/config/scenarios/$scenario.yaml" --out "$out/$scenario" \
    --domain-id 60 >"$out.$scenario.log" 2>&1 || { echo "$scenario failed, see $out.$scenario.log" >&2; exit 1; }
  "$root/build/bin/teleop-report" "$out/$scenario" --quiet --no-figures
  runs+=("$out/$scenario")
done
/usr/bin/python3 "$root/tools/scenario_results.py" "${runs[@]}"
