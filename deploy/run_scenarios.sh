#!/usr/bin/env bash
# Runs every chapter 6 scenario end to end (teleop-launch + teleop-report), prints the table of
# measured results next to the seed's and writes the seed-style figures (docs/results.md and
# docs/figures/ hold the last ones).
# Usage: deploy/run_scenarios.sh [OUT_DIR [FIGURE_DIR]]   (defaults out/scenarios, OUT_DIR/figures)
# Environment: DOMAIN_ID (default 60), the DDS domain of the runs. Needs a build (deploy/build.sh).
set -euo pipefail
root="$(cd "$(dirname "$0")/.." && pwd)"
out="${1:-$root/out/scenarios}"
figures="${2:-$out/figures}"
domain="${DOMAIN_ID:-60}"
mkdir -p "$out"
runs=()
# scenario[:deployment]; the titan_kinematic_* runs name the kinematic slave driver (no servo lag)
# in their files (slave_driver: kinematic), as the seed's simulation had none.
for entry in jla_plus_y jla_minus_x obstacle_plus_z obstacle_plus_y jvlc_plus_z jvlc_plus_x \
             titan_dls_plus_z titan_dls_xz titan_kinematic_plus_z titan_kinematic_xz titan_kinematic_jvlc_plus_x \
             titan_kinematic_lambda35 \
             titan_kinematic_lambdasq35 demo; do
  scenario="${entry%%:*}"
  deployment=local
  [[ "$entry" == *:* ]] && deployment="${entry#*:}"
  # A stalled run (the master's scenario fell behind the wall clock on a loaded machine) draws
  # figures that are not the scenario's: it is run again, up to three times.
  for attempt in 1 2 3; do
    echo "== $scenario ($deployment)${attempt/#1/}" >&2
    status=0
    "$root/build/bin/teleop-launch" --scenario "$root/config/scenarios/$scenario.yaml" \
      --config "$root/config/deployments/$deployment.yaml" --out "$out/$scenario" \
      --domain-id "$domain" >"$out/$scenario.log" 2>&1 || status=$?
    [ "$status" -eq 0 ] || { echo "$scenario failed, see $out/$scenario.log" >&2; exit 1; }
    "$root/build/bin/teleop-report" "$out/$scenario" --quiet --no-figures
    quiet=0
    /usr/bin/python3 "$root/tools/scenario_results.py" --check-quiet "$out/$scenario" || quiet=$?
    [ "$quiet" -eq 0 ] && break
    [ "$quiet" -eq 3 ] || exit 1
    [ "$attempt" -lt 3 ] || { echo "$scenario stalled three times: run it on a quieter machine" >&2; exit 1; }
  done
  runs+=("$out/$scenario")
done
/usr/bin/python3 "$root/tools/scenario_results.py" --figures "$figures" "${runs[@]}"
