#!/usr/bin/env bash
# deploy/netns/run.sh as a user meets it: --help (of run.sh and of its helper commands), argument
# errors (exit 2), the skip code 77 for a user who is not root, and the teardown on every exit
# path: SIGTERM mid-run, Ctrl-C (SIGINT) during the start, a run that teleop-launch refuses, and
# --timeout (no namespace or process of the run may remain).
#   run_sh_cli_test.sh SOURCE_DIR BIN_DIR OUT_DIR
set -uo pipefail
source_dir="$1" bin_dir="$2" out="$3"
run="$source_dir/deploy/netns/run.sh"
scenario="$source_dir/config/scenarios/titan_dls_plus_z.yaml"
failures=0
expect() {  # expect CODE TEXT COMMAND...
  local want="$1" text="$2" got
  shift 2
  "$@" >/tmp/run_sh_cli_$$.log 2>&1
  got=$?
  if [[ "$got" == "$want" ]]; then echo "PASS $text (exit $got)"; else
    echo "FAIL $text: exit $got, expected $want"; sed 's/^/    /' /tmp/run_sh_cli_$$.log; failures=$((failures + 1)); fi
}
expect 0 "--help" "$run" --help
for helper in netns_run.py make_deployment.py station_exec.sh summarize.py; do
  expect 0 "$helper --help" "$source_dir/deploy/netns/$helper" --help
done
"$run" --help | grep -q -- "--placement" || { echo "FAIL --help does not describe --placement"; failures=$((failures + 1)); }
expect 2 "missing --scenario" "$run" --out "$out/x" --bin-dir "$bin_dir"
expect 2 "unknown option" "$run" --scenario "$scenario" --out "$out/x" --bin-dir "$bin_dir" --frobnicate
expect 2 "bad --placement" "$run" --scenario "$scenario" --out "$out/x" --bin-dir "$bin_dir" --placement moon
expect 2 "bad --delay-ms" "$run" --scenario "$scenario" --out "$out/x" --bin-dir "$bin_dir" --delay-ms fast
expect 2 "missing --deployment file" "$run" --scenario "$scenario" --out "$out/x" --bin-dir "$bin_dir" --deployment /nonexistent.yaml
"$run" --help | grep -q -- "--open" || { echo "FAIL --help does not describe --open"; failures=$((failures + 1)); }
expect 2 "restart without kill" "$run" --scenario "$scenario" --out "$out/x" --bin-dir "$bin_dir" --restart-mapper-at 2

if [[ "$(id -u)" -ne 0 ]]; then
  echo "SKIPPED (after the argument checks): not root, so the skip code and teardown cannot be exercised"
  exit 77
fi
if command -v setpriv >/dev/null && id nobody >/dev/null 2>&1; then
  # nobody may not be able to enter this clone (a clone under a 0700 folder, e.g. a home folder):
  # it runs a copy of what run.sh needs to reach its root check, in a folder it can read, with
  # stand-ins for the station executables (the run skips before starting any).
  copy="$(mktemp -d /tmp/run_sh_cli_nobody_src_XXXXXX)"
  mkdir -p "$copy/deploy" "$copy/tools/teleop_launch" "$copy/config/scenarios" "$copy/bin"
  cp -r "$source_dir/deploy/netns" "$copy/deploy/"
  cp "$source_dir"/deploy/*.py "$copy/deploy/"
  cp "$source_dir"/tools/teleop_launch/*.py "$copy/tools/teleop_launch/"
  cp "$scenario" "$copy/config/scenarios/"
  for exe in teleop-launch teleop-master teleop-mapper teleop-slave; do printf '#!/bin/sh\nexit 1\n' >"$copy/bin/$exe"; done
  chmod -R a+rX "$copy"
  chmod a+x "$copy"/bin/*
  expect 77 "not root skips" setpriv --reuid=nobody --regid=nogroup --clear-groups "$copy/deploy/netns/run.sh" \
    --scenario "$copy/config/scenarios/$(basename "$scenario")" --out "/tmp/run_sh_cli_nobody_$$" --bin-dir "$copy/bin"
  rm -rf "$copy" "/tmp/run_sh_cli_nobody_$$"
fi

# Interrupt mid-run.
mkdir -p "$out"
rm -rf "$out/interrupted"
"$run" --scenario "$scenario" --out "$out/interrupted" --bin-dir "$bin_dir" >"$out/interrupted.log" 2>&1 &
pid=$!
for ((i = 0; i < 300; i++)); do
  grep -q "t= 1.0" "$out/interrupted.log" 2>/dev/null && break
  kill -0 "$pid" 2>/dev/null || break
  sleep 0.1
done
if ! grep -q "t= 1.0" "$out/interrupted.log"; then
  if ip netns add "probe_$$" 2>/dev/null; then ip netns del "probe_$$"; else
    echo "SKIPPED: ip netns unusable"; exit 77; fi
  echo "FAIL the run did not get under way:"; cat "$out/interrupted.log"; exit 1
fi
during="$(ip netns list | grep -c "^tl${pid}_" || true)"
station_pids="$(for ns in $(ip netns list | awk '{print $1}' | grep "^tl${pid}_"); do ip netns pids "$ns"; done)"
kill -TERM "$pid"
wait "$pid"
rc=$?
[[ "$during" == 4 ]] && echo "PASS 4 namespaces during the run" || { echo "FAIL $during namespaces during the run"; failures=$((failures + 1)); }
[[ "$rc" != 0 ]] && echo "PASS interrupted run exits $rc" || { echo "FAIL interrupted run exits 0"; failures=$((failures + 1)); }
left="$(ip netns list | grep -c "^tl${pid}_" || true)"
[[ "$left" == 0 ]] && echo "PASS no namespace left" || { echo "FAIL $left namespaces left"; failures=$((failures + 1)); }
alive=0
for p in $station_pids; do kill -0 "$p" 2>/dev/null && alive=$((alive + 1)); done
[[ -n "$station_pids" && "$alive" == 0 ]] && echo "PASS the $(wc -w <<<"$station_pids") processes of the run are gone" ||
  { echo "FAIL $alive of the run's processes ($station_pids) still alive"; failures=$((failures + 1)); }
namespaces_of() {  # namespaces_of LOG: the tl<pid>_ tag the run's log names
  grep -o 'namespaces: tl[0-9]*_' "$1" | head -1 | sed 's/namespaces: //'
}
# Ctrl-C while the run starts (right after the namespaces exist): exit 130, nothing left.
"$run" --scenario "$scenario" --out "$out/ctrl_c" --bin-dir "$bin_dir" >"$out/ctrl_c.log" 2>&1 &
pid=$!
for ((i = 0; i < 300; i++)); do
  grep -q "namespaces: tl" "$out/ctrl_c.log" 2>/dev/null && break
  sleep 0.05
done
kill -INT "$pid"
wait "$pid"
rc=$?
[[ "$rc" == 130 ]] && echo "PASS Ctrl-C during the start exits 130" || { echo "FAIL Ctrl-C during the start: exit $rc"; failures=$((failures + 1)); }
left="$(ip netns list | grep -c "^tl${pid}_" || true)"
[[ "$left" == 0 ]] && echo "PASS no namespace left after Ctrl-C" || { echo "FAIL $left namespaces left after Ctrl-C"; failures=$((failures + 1)); }
# A run that fails to start (teleop-launch refuses the scenario's slave_ik before any station
# starts): teleop-launch's exit code 1, nothing left.
"$run" --scenario "$source_dir/tests/integration/data/bad_slave_ik_scenario.yaml" --out "$out/failed_start" \
  --bin-dir "$bin_dir" >"$out/failed_start.log" 2>&1
rc=$?
tag="$(namespaces_of "$out/failed_start.log")"
[[ "$rc" == 1 ]] && echo "PASS a refused start exits 1" || { echo "FAIL a refused start: exit $rc"; failures=$((failures + 1)); }
if [[ -n "$tag" ]] && ! ip netns list | grep -q "^$tag"; then echo "PASS no namespace left after the refused start"; else
  echo "FAIL namespaces '$tag' left after the refused start"; failures=$((failures + 1)); fi
# Its own timeout ends a run and tears down (an outer SIGKILL could not).
"$run" --scenario "$scenario" --out "$out/timeout" --bin-dir "$bin_dir" --timeout 4 >"$out/timeout.log" 2>&1
rc=$?
[[ "$rc" == 124 ]] && echo "PASS --timeout 4 ends the run with 124" || { echo "FAIL --timeout 4: exit $rc"; failures=$((failures + 1)); }
tag="$(namespaces_of "$out/timeout.log")"
if [[ -n "$tag" ]] && ! ip netns list | grep -q "^$tag"; then echo "PASS no namespace left after the timeout"; else
  echo "FAIL namespaces '$tag' left after the timeout"; failures=$((failures + 1)); fi
rm -f /tmp/run_sh_cli_$$.log
((failures == 0)) && echo "all checks passed" || echo "$failures check(s) failed"
((failures == 0))
