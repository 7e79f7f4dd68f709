#!/usr/bin/env bash
# The kinematics demo: FK and Jacobian of both arms, and the Titan IK solvers on one target.
set -euo pipefail
root="$(cd "$(dirname "$0")/.." && pwd)"
kin="$root/build/bin/teleop-kin"
titan="$root/config/robots/titan.yaml"
wam="$root/config/robots/wam.yaml"

echo "== WAM master: EE pose at (0, 0, 0, 90, 0, 45, 0) deg (wam.yaml's initial_deg)"
"$kin" fk --robot "$wam" --joints 0,0,0,1.5707963,0,0.7853982,0
echo "== Titan slave: EE pose outstretched (q = 0): the 2 m reach of section 3.2"
"$kin" fk --robot "$titan" --joints 0,0,0,0,0,0
echo "== Titan slave: Jacobian at (0, 30, -60, 30, 0, 0) deg"
"$kin" jacobian --robot "$titan" --joints 0,0.5235988,-1.0471976,0.5235988,0,0
target="$("$kin" fk --robot "$titan" --joints 0.2,0.6,-1.1,0.4,0.1,0.2)"
echo "== Titan IK to $target"
for solver in pinv dls transpose adaptive_dls; do
  extra=()
  [ "$solver" = dls ] && extra=(--damping 0.05)
  printf '%-13s ' "$solver"
  "$kin" ik --robot "$titan" --target "$target" --solver "$solver" --max-iterations 500 "${extra[@]}" || true
done
