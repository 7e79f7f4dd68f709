#!/usr/bin/env bash
# One run's e-stop rounds, as teleop-launch's run: command (its environment names the domain, the
# deployment and the run folder). Appends one JSON line per command to
# $TELEOP_LAUNCH_OUT/estop_rounds.jsonl, each tagged with its console mode:
#   fresh:  a new teleopctl process per command (a new participant: discovery, and with DDS
#           Security the authentication handshake, before the first station confirms);
#   watch:  one teleopctl watch for all rounds (one participant, matched before the first round).
# Usage: rounds.sh ROUNDS PAUSE_S
set -uo pipefail
rounds="${1:-5}"
pause="${2:-0.4}"
bin="${TELEOP_BIN_DIR:?TELEOP_BIN_DIR: the folder of teleopctl}"
out="${TELEOP_LAUNCH_OUT:?run me as a run: command of teleop-launch}/estop_rounds.jsonl"
ctl=("$bin/teleopctl" --config "$TELEOP_LAUNCH_CONFIG" --domain-id "$TELEOP_LAUNCH_DOMAIN_ID")
tag() { sed -u "s/^{/{\"mode\": \"$1\", /" >>"$out"; }

for _ in $(seq "$rounds"); do
  "${ctl[@]}" estop --json --timeout 5 | tag fresh
  sleep "$pause"
  "${ctl[@]}" reset --json --timeout 5 | tag fresh
  sleep "$pause"
done
{
  sleep 2  # the watch console's participant matches the stations first: then no handshake per command
  for _ in $(seq "$rounds"); do
    echo estop
    sleep "$pause"
    echo reset
    sleep "$pause"
  done
} | "${ctl[@]}" watch --json --period 0 --timeout 5 | grep --line-buffered -v '^\[' | tag watch
