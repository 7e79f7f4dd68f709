#!/usr/bin/env bash
# Starts one station inside a network namespace with its host's deployment file:
#   station_exec.sh NAMESPACE CONFIG PROGRAM ARGS...
# Used by deploy/netns/run.sh as a teleop-launch --wrap command. teleop-launch passes every
# station the same `--config FILE`; this wrapper replaces that file with CONFIG (the per-host
# file, which may differ in transport.impairment), then execs `ip netns exec`, so the station
# keeps this process's pid and receives the launcher's signals itself.
set -euo pipefail
usage="usage: $0 NAMESPACE CONFIG PROGRAM ARGS...  (runs PROGRAM in NAMESPACE with --config CONFIG)"
if [[ "${1:-}" == -h || "${1:-}" == --help ]]; then
  echo "$usage"
  exit 0
fi
if (($# < 3)); then
  echo "$usage" >&2
  exit 2
fi
ns="$1"
config="$2"
shift 2
args=()
while (($#)); do
  if [[ "$1" == --config && $# -ge 2 ]]; then
    args+=(--config "$config")
    shift 2
  else
    args+=("$1")
    shift
  fi
done
exec "$(command -v ip)" netns exec "$ns" "${args[@]}"
