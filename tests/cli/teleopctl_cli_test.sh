#!/usr/bin/env bash
# teleopctl as an operator runs it, with no station running (a private domain of the open local
# deployment): --help everywhere, usage errors exit 2, a command no station confirms exits 1 and
# names every station of the deployment, and without --config it finds the deployment beside its
# executable or through TELEOP_DEPLOYMENT, or says what it tried.
# Usage: teleopctl_cli_test.sh TELEOPCTL SOURCE_DIR WORK_DIR
set -uo pipefail
exe=$(readlink -f "$1")
src=$2
work=$3
open="$src/config/deployments/local_open.yaml"
domain=229
fail=0
check() {  # DESCRIPTION EXPECTED_CODE OUTPUT_SUBSTRING COMMAND...
  local what=$1 want=$2 text=$3
  shift 3
  local out code
  out=$("$@" 2>&1)
  code=$?
  if [[ $code -ne $want ]]; then echo "FAIL: $what: exit $code (expected $want): $out"; fail=1; return 1; fi
  if [[ -n "$text" && "$out" != *"$text"* ]]; then echo "FAIL: $what: output lacks '$text': $out"; fail=1; return 1; fi
  echo "ok: $what"
}

for sub in "" engage disengage estop reset scale status watch; do
  check "--help $sub" 0 "Usage" "$exe" $sub --help
done
check "no subcommand" 2 "" "$exe" --config "$open"
check "bad station name" 2 "" "$exe" --config "$open" engage --target 'bad name!'
check "bad --stations" 2 "" "$exe" --config "$open" --stations 'master,bad name' estop
check "scale out of range" 2 "out of range" "$exe" --config "$open" scale 1e9
check "estop nobody confirms" 1 "NOT confirmed by master, mapper, slave" \
  "$exe" --config "$open" --domain-id $domain estop --timeout 0.5
check "reset to one station" 1 "NOT confirmed by slave" \
  "$exe" --config "$open" --domain-id $domain reset --target slave --timeout 0.3
check "--stations" 1 "NOT confirmed by mapper" \
  "$exe" --config "$open" --domain-id $domain --stations mapper disengage --timeout 0.3
out=$("$exe" --config "$open" --domain-id $domain estop --timeout 0.3 --json 2>/dev/null)
[[ "$out" == *'"confirmed":false'* && "$out" == *'"state":"not_confirmed"'* ]] && echo "ok: --json" ||
  { echo "FAIL: --json: $out"; fail=1; }
check "watch: bad line, then end of input" 1 "unknown command 'jump'" \
  bash -c "printf 'jump\n' | '$exe' --config '$open' --domain-id $domain watch --period 0 --timeout 0.3"
check "watch: estop nobody confirms" 1 "NOT confirmed by master, mapper, slave" \
  bash -c "printf 'estop\n' | '$exe' --config '$open' --domain-id $domain watch --period 0 --timeout 0.3"
check "watch: silent stations are named" 0 "teleopctl: no status from slave for" \
  bash -c "(sleep 1.5; echo quit) | '$exe' --config '$open' --domain-id $domain watch --period 0 --silence-s 0.5"
out=$(bash -c "(sleep 1.5; echo quit) | '$exe' --config '$open' --domain-id $domain watch --json --silence-s 0.5" 2>/dev/null)
[[ "$out" == *'"event":"silent"'*'"station":"mapper"'* ]] && echo "ok: watch --json silence" ||
  { echo "FAIL: watch --json silence: $out"; fail=1; }
# No station answers: the watch adds a participant after each wait (0.5 s, then 1 s), three at most.
out=$(bash -c "(sleep 3.5; echo quit) | '$exe' --config '$open' --domain-id $domain watch --period 0 --silence-s 0.3 --rejoin-after-s 0.5" 2>&1)
[[ "$out" == *"one more participant joins (2 in all)"* && "$out" == *"one more participant joins (3 in all)"* &&
   "$out" != *"(4 in all)"* ]] && echo "ok: watch joins participants, three at most" ||
  { echo "FAIL: watch joins participants, three at most: $out"; fail=1; }
# A one-shot command that nobody confirms: participants join after 0.2 s each, three at most.
out=$("$exe" --config "$open" --domain-id $domain estop --timeout 1.5 --rejoin-after-s 0.2 2>&1)
n=$(grep -c "one more participant writes the command" <<<"$out")
[[ $n -eq 2 && "$out" == *"NOT confirmed by master, mapper, slave"* ]] && echo "ok: one-shot joins participants, three at most" ||
  { echo "FAIL: one-shot joins participants, three at most ($n): $out"; fail=1; }

# Outside the repository: a copy of teleopctl in bin/ of an empty tree has no deployment beside it.
rm -rf "$work" && mkdir -p "$work/tree/bin"
cp "$exe" "$work/tree/bin/teleopctl"
(cd "$work" && check "no deployment found" 1 "no deployment file given" env -u TELEOP_DEPLOYMENT "$work/tree/bin/teleopctl" status --wait 0.1) || fail=1
check "TELEOP_DEPLOYMENT" 1 "no station reported status" \
  env TELEOP_DEPLOYMENT="$open" "$work/tree/bin/teleopctl" --domain-id $domain status --wait 0.2
check "TELEOP_DEPLOYMENT not a file" 1 "not a file" env TELEOP_DEPLOYMENT="$work/none.yaml" "$work/tree/bin/teleopctl" status
# The build tree's own copy finds the repository's local.yaml from any working directory.
(cd / && check "from /" 1 "no station reported status" env -u TELEOP_DEPLOYMENT \
  TELEOP_PKI_DIR="${TELEOP_PKI_DIR:-$src/build/pki/local}" "$exe" --domain-id $domain status --wait 0.2) || fail=1
rm -rf "$work"
exit $fail
