#!/usr/bin/env bash
# teleop-kin as a user runs it: JSON shapes, fk -> ik round trip, exit codes for wrong arguments.
set -u
kin="$1"; root="$2"
titan="$root/config/robots/titan.yaml"; wam="$root/config/robots/wam.yaml"
failures=0
check() { if eval "$2"; then echo "ok   $1"; else echo "FAIL $1"; failures=$((failures + 1)); fi; }
json_ok() { python3 -c "import json,sys; d=json.load(sys.stdin); $1" ; }

out="$("$kin" fk --robot "$titan" --joints 0,0,0,0,0,0)"
check "fk prints position and 3x3 rotation" \
  "echo '$out' | json_ok 'p=d[\"position\"]; r=d[\"rotation\"]; assert len(p)==3 and len(r)==3 and all(len(x)==3 for x in r); assert abs(p[0]-1.99735)<1e-9'"
out="$("$kin" jacobian --robot "$wam" --joints 0,0.1,0.2,1.5,0.3,0.2,0.1)"
check "jacobian prints 6 rows of 7" "echo '$out' | json_ok 'j=d[\"jacobian\"]; assert len(j)==6 and all(len(r)==7 for r in j)'"
target="$("$kin" fk --robot "$titan" --joints 0.1,0.5,-1.0,0.3,0.2,-0.1)"
out="$("$kin" ik --robot "$titan" --target "$target" --solver pinv)"; rc=$?
check "ik pinv round trip converges (exit 0)" "[ $rc -eq 0 ] && echo '$out' | json_ok 'assert d[\"status\"]==\"converged\" and d[\"residual\"]<1e-4 and len(d[\"joints\"])==6'"
"$kin" fk --robot "$titan" --joints 1,2 >/dev/null 2>&1; rc=$?
check "wrong joint count exits 2" "[ $rc -eq 2 ]"
"$kin" fk --robot "$titan" --joints 1,x,0,0,0,0 >/dev/null 2>&1; rc=$?
check "non-numeric joint exits 2" "[ $rc -eq 2 ]"
"$kin" fk >/dev/null 2>&1; rc=$?
check "missing --robot exits 2" "[ $rc -eq 2 ]"
"$kin" >/dev/null 2>&1; rc=$?
check "no subcommand exits 2" "[ $rc -eq 2 ]"
"$kin" ik --robot "$titan" --target 1,2,3 --solver magic >/dev/null 2>&1; rc=$?
check "unknown solver exits 2" "[ $rc -eq 2 ]"
"$kin" ik --robot "$wam" --target 0.4,0,0.4 >/dev/null 2>&1; rc=$?
check "ik on a 7-joint robot exits 2" "[ $rc -eq 2 ]"
err="$("$kin" fk --robot "$root/tests/data/bad_robots/bad_angle.yaml" --joints 0,0 2>&1 >/dev/null)"; rc=$?
check "bad robot file exits 1 naming file and key" "[ $rc -eq 1 ] && grep -qF \"bad_angle.yaml:5:33: key 'dh[1].alpha'\" <<< \"\$err\""
for sub in fk jacobian ik; do
  "$kin" $sub --help >/dev/null 2>&1; rc=$?
  check "$sub --help exits 0" "[ $rc -eq 0 ]"
done
echo "$((14 - failures)) passed, $failures failed"
[ $failures -eq 0 ]
