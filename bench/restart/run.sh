#!/usr/bin/env bash
# Restart-recovery benchmark (docs/restart_recovery.md): for each transport and each station,
# one teleop-launch run in which the station is killed with SIGKILL and started again CYCLES
# times (restart_cycles.py), then the e2e latency and CPU of each transport without restarts
# (transport_latency.py), summarised into bench/results/restart.{json,md} (summarize.py).
#
#   bench/restart/run.sh            # 50 cycles per station and transport, ~45 min
#   bench/restart/run.sh --quick    # 5 cycles, 10 s latency runs, ~6 min (results into OUT_ROOT only)
#
# Environment (all optional):
#   BUILD_DIR    build tree (default ROOT/build-restart-bench; RelWithDebInfo), built here unless SKIP_BUILD=1
#   JOBS         build jobs (default 2)
#   CYCLES       restarts per run (default 50; --quick 5)
#   STATIONS     default "master mapper slave"
#   TRANSPORTS   default "udp shm shm_no_datasharing shm_fastdds_ids":
#                  udp              teleop_participant_udp, the profile of the shipped local deployments
#                                   (UDPv4 only, no data-sharing)
#                  shm              teleop_participant (shared memory, UDPv4 and data-sharing, restart-safe
#                                   participant ids: common/transport shm_ports.hpp)
#                  shm_no_datasharing  shm with data-sharing off (bench/restart/profiles_shm_no_datasharing.xml)
#                  shm_fastdds_ids  shm with Fast DDS 2.9's own participant ids, which reuse a killed
#                                   process's ports (the behaviour before the fix: profiles_fastdds_ids.xml)
#   DEPLOYMENT   default config/deployments/local.yaml (secured)
#   GAP_S        kill -> restart (default 0.3); PERIOD_S kill -> next kill (default 4)
#   LATENCY_RATES  default "100 1000"; LATENCY_S seconds per latency run (default 60; --quick 10);
#   LATENCY_REPEATS  latency runs per transport and rate, interleaved (default 3; --quick 1)
#   DOMAIN_BASE  first DDS domain id (default 202; one per run, up to 219)
#   OUT_ROOT     run folders (default BUILD_DIR/restart_runs/<date>)
#   RESULTS      results folder (default bench/results; --quick: OUT_ROOT)
#   TELEOP_PKI_DIR  DDS Security PKI (default BUILD_DIR/pki/local, made by the build)
# Exit 0 when every run finished and the summary was written (whatever the times: the summary
# says whether the target was met), 1 otherwise, 2 on bad arguments.
set -euo pipefail
HERE="$(cd "$(dirname "$0")" && pwd)"
ROOT="$(cd "$HERE/../.." && pwd)"
PYTHON=/usr/bin/python3

quick=0
case "${1:-}" in
  "") ;;
  --quick) quick=1 ;;
  -h|--help) sed -n '2,29p' "$0" | sed 's/^# \{0,1\}//'; exit 0 ;;
  *) echo "run.sh: unknown argument '$1' (see --help)" >&2; exit 2 ;;
esac

BUILD_DIR="${BUILD_DIR:-$ROOT/build-restart-bench}"
JOBS="${JOBS:-2}"
STATIONS="${STATIONS-master mapper slave}"
TRANSPORTS="${TRANSPORTS-udp shm shm_no_datasharing shm_fastdds_ids}"
DEPLOYMENT="${DEPLOYMENT:-$ROOT/config/deployments/local.yaml}"
GAP_S="${GAP_S:-0.3}"
PERIOD_S="${PERIOD_S:-4}"
LATENCY_RATES="${LATENCY_RATES-100 1000}"
DOMAIN_BASE="${DOMAIN_BASE:-202}"
if (( quick )); then
  CYCLES="${CYCLES:-5}"; LATENCY_S="${LATENCY_S:-10}"; LATENCY_REPEATS="${LATENCY_REPEATS:-1}"
else
  CYCLES="${CYCLES:-50}"; LATENCY_S="${LATENCY_S:-60}"; LATENCY_REPEATS="${LATENCY_REPEATS:-3}"
fi
stamp="$(date -u +%Y%m%dT%H%M%SZ)"
OUT_ROOT="${OUT_ROOT:-$BUILD_DIR/restart_runs/$stamp}"
if (( quick )); then RESULTS="${RESULTS:-$OUT_ROOT}"; else RESULTS="${RESULTS:-$ROOT/bench/results}"; fi
export TELEOP_PKI_DIR="${TELEOP_PKI_DIR:-$BUILD_DIR/pki/local}"
BIN="$BUILD_DIR/bin"

for t in $TRANSPORTS; do
  case "$t" in shm|udp|shm_no_datasharing|shm_fastdds_ids) ;; *) echo "run.sh: unknown transport '$t'" >&2; exit 2 ;; esac
done
for s in $STATIONS; do
  case "$s" in master|mapper|slave) ;; *) echo "run.sh: unknown station '$s'" >&2; exit 2 ;; esac
done

transport_args() {  # the restart_cycles.py / transport_latency.py options of a transport
  case "$1" in
    udp) echo "--participant-profile teleop_participant_udp" ;;
    shm) echo "--participant-profile teleop_participant" ;;
    shm_no_datasharing) echo "--profiles-file $HERE/profiles_shm_no_datasharing.xml --participant-profile teleop_participant" ;;
    shm_fastdds_ids) echo "--profiles-file $HERE/profiles_fastdds_ids.xml --participant-profile teleop_participant" ;;
  esac
}

domains=()
latency_domain=()
next_domain() {
  DOMAIN=$((DOMAIN_BASE + ${#domains[@]}))
  if (( DOMAIN > 219 )); then echo "run.sh: more runs than domains 202..219; set DOMAIN_BASE lower or run fewer" >&2; exit 2; fi
  domains+=("$DOMAIN")
}
cleanup() {
  # Every participant of the runs is gone (each run's launcher stops its stations): remove what
  # the killed stations left in /dev/shm, only for the domains of these runs.
  if [[ -x "$BIN/teleop-shm-clean" && ${#domains[@]} -gt 0 ]]; then "$BIN/teleop-shm-clean" -q "${domains[@]}" || true; fi
}
trap cleanup EXIT

if [[ "${SKIP_BUILD:-0}" != 1 ]]; then
  cmake -S "$ROOT" -B "$BUILD_DIR" -DCMAKE_BUILD_TYPE=RelWithDebInfo >/dev/null
  cmake --build "$BUILD_DIR" -j "$JOBS" --target teleop-launch teleop-master teleop-mapper teleop-slave teleop-shm-clean pki_local
fi
mkdir -p "$OUT_ROOT" "$RESULTS"
load_before="$(uptime)"
started="$(date -u '+%Y-%m-%d %H:%M UTC')"
echo "run.sh: runs in $OUT_ROOT; load: $load_before"

failed=0
for transport in $TRANSPORTS; do
  for station in $STATIONS; do
    next_domain
    # shellcheck disable=SC2046
    "$PYTHON" "$HERE/restart_cycles.py" run --station "$station" --cycles "$CYCLES" --gap-s "$GAP_S" --period-s "$PERIOD_S" \
      --deployment "$DEPLOYMENT" --domain-id "$DOMAIN" --bin-dir "$BIN" --label "$transport/$station" \
      --out "$OUT_ROOT/restart_${transport}_${station}" $(transport_args "$transport") || failed=1
  done
done
# The latency runs interleave the transports (A/B/A/B...), so that a change of the machine's load
# during the runs shows in every transport alike; each repeat reuses its transport's domain.
for (( repeat = 1; repeat <= LATENCY_REPEATS; repeat++ )); do
  k=0
  for transport in $TRANSPORTS; do
    [[ "$transport" == shm_fastdds_ids ]] && continue  # same data path as shm
    for rate in $LATENCY_RATES; do
      if (( repeat == 1 )); then next_domain; latency_domain[k]=$DOMAIN; fi
      # shellcheck disable=SC2046
      "$PYTHON" "$HERE/transport_latency.py" --rate-hz "$rate" --duration-s "$LATENCY_S" --deployment "$DEPLOYMENT" \
        --domain-id "${latency_domain[k]}" --bin-dir "$BIN" --label "$transport" \
        --out "$OUT_ROOT/latency_${transport}_${rate}hz_${repeat}" $(transport_args "$transport") || failed=1
      k=$((k + 1))
    done
  done
done

machine="$(uname -srm); $(nproc) CPUs ($(grep -m1 'model name' /proc/cpuinfo | cut -d: -f2- | sed 's/^ *//')); Fast DDS $(dpkg-query -W -f='${Version}' libfastrtps2.9 2>/dev/null || echo '?')"
args=()
(( quick )) && args+=(--quick)
command="DEPLOYMENT=${DEPLOYMENT#"$ROOT"/} CYCLES=$CYCLES GAP_S=$GAP_S PERIOD_S=$PERIOD_S STATIONS=\"$STATIONS\" TRANSPORTS=\"$TRANSPORTS\" LATENCY_RATES=\"$LATENCY_RATES\" LATENCY_S=$LATENCY_S LATENCY_REPEATS=$LATENCY_REPEATS bench/restart/run.sh ${args[*]:-}"
"$PYTHON" "$HERE/summarize.py" --out-root "$OUT_ROOT" --json "$RESULTS/restart.json" --md "$RESULTS/restart.md" \
  --command "$command" --machine "$machine" --load-before "$load_before" --load-after "$(uptime)" --started "$started"
echo "run.sh: $RESULTS/restart.md"
exit $failed
