#!/usr/bin/env bash
# The time from an operator command to the last station's confirmation (issue 20, item 1), on the
# running system: teleop-launch with bench/estop/hold_still.yaml (every station up for 60 s),
# bench/estop/rounds.sh as its run: command
# (ROUNDS e-stop/reset rounds with a fresh teleopctl per command, then ROUNDS with one teleopctl
# watch), for the secured and the open local deployment on this host (loopback) and, as root, on
# the network-namespace test bed (deploy/netns/run.sh: three hosts, UDPv4). Writes
# bench/results/estop_confirmation.{json,md} (summarize.py).
# Usage: bench/estop/run.sh [--quick]   (--quick: 2 rounds, loopback only)
# Environment: BUILD_DIR (default <repo>/build: teleop-launch, teleopctl, the stations),
# ROUNDS (default 8), OUT (run folders, default <repo>/build/bench-estop), DOMAIN (default 90).
set -euo pipefail
if [[ "${1:-}" == "-h" || "${1:-}" == "--help" ]]; then
  sed -n '2,/^set -euo/p' "${BASH_SOURCE[0]}" | sed '$d' | sed 's/^# \{0,1\}//'
  exit 0
fi
ROOT="$(cd "$(dirname "${BASH_SOURCE[0]}")/../.." && pwd)"
BUILD_DIR="${BUILD_DIR:-$ROOT/build}"
OUT="${OUT:-$ROOT/build/bench-estop}"
ROUNDS="${ROUNDS:-8}"
DOMAIN="${DOMAIN:-90}"
QUICK=0
[[ "${1:-}" == "--quick" ]] && { QUICK=1; ROUNDS=2; }
export TELEOP_BIN_DIR="$BUILD_DIR/bin"
export TELEOP_PKI_DIR="${TELEOP_PKI_DIR:-$BUILD_DIR/pki/local}"
scenario="$ROOT/bench/estop/hold_still.yaml"
rounds="$ROOT/bench/estop/rounds.sh $ROUNDS 0.4"
runs=()

loopback() {  # NAME DEPLOYMENT
  local dir="$OUT/$1"
  rm -rf "$dir"
  echo "[estop-bench] $1: teleop-launch --config $2" >&2
  "$BUILD_DIR/bin/teleop-launch" --scenario "$scenario" --out "$dir" --config "$2" --domain-id "$DOMAIN" \
    --at "1=run:$rounds" >"$OUT/$1.log" 2>&1 || echo "[estop-bench] $1: teleop-launch exited $? (see $OUT/$1.log)" >&2
  runs+=("$1=$dir")
}

netns() {  # NAME [--open]
  local dir="$OUT/$1"
  rm -rf "$dir"
  echo "[estop-bench] $1: deploy/netns/run.sh $*" >&2
  "$ROOT/deploy/netns/run.sh" --scenario "$scenario" --out "$dir" --bin-dir "$BUILD_DIR/bin" --domain-id "$DOMAIN" \
    --at "1=run:$rounds" "${@:2}" >"$OUT/$1.log" 2>&1 || echo "[estop-bench] $1: netns run exited $? (see $OUT/$1.log)" >&2
  runs+=("$1=$dir")
}

mkdir -p "$OUT" "$ROOT/bench/results"
loopback loopback_secured "$ROOT/config/deployments/local.yaml"
loopback loopback_open "$ROOT/config/deployments/local_open.yaml"
if [[ $QUICK -eq 0 ]]; then
  if [[ $(id -u) -eq 0 ]] && ip netns list >/dev/null 2>&1; then
    netns netns_secured
    netns netns_open --open
  else
    echo "[estop-bench] not root: the netns rows are skipped" >&2
  fi
fi
/usr/bin/python3 "$ROOT/bench/estop/summarize.py" --command "bench/estop/run.sh${1:+ $1}" \
  --out-json "$ROOT/bench/results/estop_confirmation.json" --out-md "$ROOT/bench/results/estop_confirmation.md" "${runs[@]}"
