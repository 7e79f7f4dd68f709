#!/usr/bin/env bash
# End-to-end latency and rate benchmarks of the system against a raw Fast DDS baseline.
# Writes bench/results/latency.json and bench/results/latency.md (docs/benchmarks_latency.md).
#
# Usage: bench/latency/run_latency.sh [--quick]
#   --quick   short runs (about 4 minutes in all) instead of 60 s per rate (about 20 minutes)
# Environment:
#   BUILD_DIR    Release build of bench/latency (the whole system plus the tools), default
#                <repo>/build-latency; configured and built here if needed
#   JOBS         build jobs (default 2)
#   RESULTS      folder of the result files (default <repo>/bench/results)
#   OUT_ROOT     run folders (recordings, logs), default <repo>/out/latency/<UTC date>
#   RATES        system rates [Hz] (default "100 1000 10000"; 10000 is the highest rate_hz the
#                deployment file accepts: "as fast as it can go")
#   GROWTH_RATES rates of the slave-count growth runs (default "100 1000")
#   GROWTH_COUNTS slave counts of the growth runs (default "1 2 4 8")
#   GROWTH_DEPLOYMENT the deployment of the growth runs (default config/deployments/local_open.yaml,
#                unsecured like the raw baseline: secured, every slave decrypts every command). A
#                secured one must name the extra slaves slave2..slave8 as identities: use
#                config/deployments/bench_growth.yaml, whose PKI (GROWTH_PKI_DIR) is the benchmark's own
#   GROWTH_PKI_DIR the PKI of a secured GROWTH_DEPLOYMENT (default BUILD_DIR/pki/bench_growth, made
#                here from GROWTH_DEPLOYMENT by deploy/security/make_pki.sh when missing)
#   SECURITY_RATES rates of the secured-vs-open comparison (default "100 1000"): every system run
#                uses the secured local.yaml (protection: encrypt); each of these rates also runs
#                with local_open.yaml and with local.yaml at protection: sign (docs/security.md);
#                bench/results/security.{json,md}
#                The raw 2-hop chain runs with the same three deployments (raw_open/sign/encrypt).
#   ONLY         "security": only the SECURITY_RATES comparison (system and raw chain, open / sign /
#                encrypt) into bench/results/security.{json,md}
#   NETNS_RATES  rates of the runs across the netns test bed's hosts (default "100 1000"): the
#                stations (deploy/netns/run.sh --open, mapper on the master host, UDPv4) and the
#                raw 2-hop chain across the same namespaces (netns_baseline.py); needs root, else
#                skipped (said in the results)
#   REALTIME_RATES rates of the real-time settings comparison (default "1000"): local_open.yaml
#                with every station at SCHED_FIFO and mlockall (docs/deployment.md), next to the
#                open run of SECURITY_RATES
#   BASE_DEPLOYMENT the deployment every system run is built on (default config/deployments/local.yaml),
#                e.g. a file with `base: .../local.yaml` that changes one setting, to compare it
#   TELEOP_PKI_DIR DDS Security PKI (default BUILD_DIR/pki/local, made by the build)
#   DOMAIN_BASE  first private DDS domain id (default random in 100..159; one id per run, up to
#                20; keep clear of the unit tests' 180..230 and of deployments' ids)
set -euo pipefail

ROOT="$(cd "$(dirname "${BASH_SOURCE[0]}")/../.." && pwd)"
HERE="$ROOT/bench/latency"
BUILD_DIR="${BUILD_DIR:-$ROOT/build-latency}"
JOBS="${JOBS:-2}"
PYTHON=/usr/bin/python3   # Debian's interpreter, with python3-yaml
RESULTS="${RESULTS:-$ROOT/bench/results}"
RATES="${RATES-100 1000 10000}"
GROWTH_RATES="${GROWTH_RATES-100 1000}"
GROWTH_COUNTS="${GROWTH_COUNTS-1 2 4 8}"
DOMAIN_FIRST="${DOMAIN_BASE:-$((100 + RANDOM % 60))}"
DOMAIN_NEXT=$DOMAIN_FIRST
QUICK=0
case "${1:-}" in
  "") ;;
  --quick) QUICK=1 ;;
  -h|--help) sed -n '2,/^set -euo/p' "${BASH_SOURCE[0]}" | sed '$d' | sed 's/^# \{0,1\}//'; exit 0 ;;
  *) echo "usage: $0 [--quick] (--help for the environment it reads)" >&2; exit 2 ;;
esac
if (( QUICK )); then
  SYSTEM_S=8; BASELINE_S=4; GROWTH_S=5
else
  SYSTEM_S=60; BASELINE_S=20; GROWTH_S=20
fi
OUT_ROOT="${OUT_ROOT:-$ROOT/out/latency/$(date -u +%Y%m%dT%H%M%SZ)}"
BIN="$BUILD_DIR/bin"
BASE_DEPLOYMENT="${BASE_DEPLOYMENT:-$ROOT/config/deployments/local.yaml}"
OPEN_DEPLOYMENT="$ROOT/config/deployments/local_open.yaml"
SECURITY_RATES="${SECURITY_RATES-100 1000}"
ONLY="${ONLY:-}"
NETNS_RATES="${NETNS_RATES-100 1000}"
REALTIME_RATES="${REALTIME_RATES-1000}"
NETNS_DEPLOYMENT="$ROOT/config/deployments/netns_mapper_on_master.yaml"
GROWTH_DEPLOYMENT="${GROWTH_DEPLOYMENT:-$OPEN_DEPLOYMENT}"
GROWTH_PKI_DIR="${GROWTH_PKI_DIR:-$BUILD_DIR/pki/bench_growth}"
# The run folders' deployment copies name the PKI by this, not by a path relative to them.
export TELEOP_PKI_DIR="${TELEOP_PKI_DIR:-$BUILD_DIR/pki/local}"
PROFILES="$ROOT/config/dds/profiles.xml"

# ---- process bookkeeping: everything started here is stopped here, by PID ----
STARTED=()
STOP="$ROOT/tools/teleop_launch/process_stop.py"
cleanup() {
  # tools/teleop_launch/process_stop.py: SIGTERM, a grace period, SIGKILL (the one stop rule).
  if (( ${#STARTED[@]} )); then /usr/bin/python3 "$STOP" --grace-s 1 "${STARTED[@]}" || true; fi
  # Segments of crashed or killed processes (only those no live process holds are removed).
  fastdds shm clean >/dev/null 2>&1 || true
  # Fast DDS 2.9 sometimes leaves bare port segments (fastrtps_port<P>, no _el lock file) that
  # `fastdds shm clean` does not see: teleop-shm-clean removes those of this script's domains
  # that no process maps (the naming rule is tools/teleop_launch/shm_cleanup.cpp).
  if (( DOMAIN_NEXT > DOMAIN_FIRST )) && [[ -x "$BIN/teleop-shm-clean" ]]; then
    "$BIN/teleop-shm-clean" --quiet $(seq "$DOMAIN_FIRST" $((DOMAIN_NEXT - 1))) || true
  fi
}
trap cleanup EXIT
trap 'exit 130' INT TERM

started() { STARTED+=("$1"); }
stop_pid() {  # stop_pid PID: SIGTERM, wait up to 10 s, then SIGKILL; then reap it
  /usr/bin/python3 "$STOP" --grace-s 10 "$1" || true
  wait "$1" 2>/dev/null || true
}
next_domain() { DOMAIN=$DOMAIN_NEXT; DOMAIN_NEXT=$((DOMAIN_NEXT + 1)); }

build() {
  # Configured every time (quick once configured): a target added since the tree was made must
  # be known before it is named below.
  cmake -S "$HERE" -B "$BUILD_DIR" -DCMAKE_BUILD_TYPE=Release >/dev/null
  cmake --build "$BUILD_DIR" -j "$JOBS" --target teleop-launch teleop-master teleop-mapper teleop-slave teleop-shm-clean \
    teleop_dds_pingpong teleop_slave_latency_probe
  # The secured runs need a development PKI (this build tree has no pki_local target).
  if [[ ! -f "$TELEOP_PKI_DIR/identity_crl.pem" ]]; then
    "$ROOT/deploy/security/make_pki.sh" "$TELEOP_PKI_DIR" --deployment "$BASE_DEPLOYMENT" >/dev/null
  fi
}

# baseline RATE HOPS MODE [SHAPE]: the raw chain, with the CPU use of its processes; SHAPE system:
# the system's data flow (the sink's feedback to the relay, an observer reading every topic)
baseline() {
  local rate=$1 hops=$2 mode=$3 shape=${4:-chain} pid sampler name="baseline_${1}hz_${2}hop_${3}"
  if [[ "$shape" != chain ]]; then name+="_$shape"; fi
  next_domain
  "$PYTHON" "$HERE/proc_sampler.py" --domain-id "$DOMAIN" --out "$OUT_ROOT/$name.procs.json" &
  sampler=$!; started "$sampler"
  "$BIN/teleop_dds_pingpong" --hops "$hops" --rate-hz "$rate" --duration-s "$BASELINE_S" --mode "$mode" --shape "$shape" \
    --domain-id "$DOMAIN" --profiles "$PROFILES" --out "$OUT_ROOT/$name.json" &
  pid=$!; started "$pid"
  wait "$pid" || echo "run_latency: baseline $rate Hz, $hops hop(s), $mode failed" >&2
  stop_pid "$sampler"
}

# raw_secured_run RATE NAME DEPLOYMENT PKI_DIR: the raw 2-hop chain of the system's shape with
# every role joining as a process of DEPLOYMENT does (its DDS Security, the system's topics and
# permissions): the cryptography of the system without the stations' work.
raw_secured_run() {
  local rate=$1 name=$2 deployment=$3 pki=$4 pid sampler
  next_domain
  "$PYTHON" "$HERE/proc_sampler.py" --domain-id "$DOMAIN" --out "$OUT_ROOT/$name.procs.json" &
  sampler=$!; started "$sampler"
  "$BIN/teleop_dds_pingpong" --hops 2 --rate-hz "$rate" --duration-s "$BASELINE_S" --mode raw --shape system \
    --domain-id "$DOMAIN" --config "$deployment" --pki-dir "$pki" --out "$OUT_ROOT/$name.json" &
  pid=$!; started "$pid"
  wait "$pid" || echo "run_latency: $name failed" >&2
  stop_pid "$sampler"
}

# system_run RATE RUN_NAME EXTRA_SLAVES MOTION_S [REPLAY_OF_RUN] [BASE_DEPLOYMENT] [PROTECTION] [PKI_DIR]
#   EXTRA_SLAVES -1: a plain run; >= 0: a growth run with that many extra slaves and the probe.
#   REPLAY_OF_RUN: replay that run's master samples (no master IK in the loop).
#   PROTECTION: sign or encrypt instead of the base deployment's, with a PKI made for it.
#   PKI_DIR: the PKI of a secured base deployment other than local.yaml's (TELEOP_PKI_DIR).
system_run() {
  local rate=$1 name=$2 extra=$3 motion_s=$4 replay=${5:-} base=${6:-$BASE_DEPLOYMENT} protection=${7:-}
  local pki="${8:-$TELEOP_PKI_DIR}"
  local dir="$OUT_ROOT/$name" sampler probe=0 launch k pids=()
  next_domain
  mkdir -p "$dir"
  "$PYTHON" "$HERE/make_run_files.py" --base-deployment "$base" --rate-hz "$rate" \
    --duration-s "$motion_s" --domain-id "$DOMAIN" --out-dir "$dir" ${replay:+--replay-run "$replay"} \
    ${protection:+--protection "$protection"}
  if [[ -n "$protection" ]]; then  # the governance says the protection: a PKI of its own
    pki="$OUT_ROOT/pki_$protection"
    [[ -f "$pki/identity_crl.pem" ]] || \
      "$ROOT/deploy/security/make_pki.sh" "$pki" --deployment "$dir/bench_deployment.yaml" >/dev/null
  fi
  "$PYTHON" "$HERE/proc_sampler.py" --domain-id "$DOMAIN" --out "$dir/procs.json" &
  sampler=$!; started "$sampler"
  if (( extra >= 0 )); then  # growth run: the probe records every slave's latency by station_id
    TELEOP_PKI_DIR="$pki" "$BIN/teleop_slave_latency_probe" --domain-id "$DOMAIN" --config "$dir/bench_deployment.yaml" --out "$dir/probe.json" \
      --rate-hz "$rate" --expected-s "$((motion_s + 30))" >"$dir/probe.log" 2>&1 &
    probe=$!; started "$probe"
    for (( k = 2; k <= extra + 1; k++ )); do
      TELEOP_PKI_DIR="$pki" "$BIN/teleop-slave" --config "$dir/bench_deployment.yaml" --scenario "$dir/bench_scenario.yaml" \
        --name "slave$k" --domain-id "$DOMAIN" >"$dir/slave$k.log" 2>&1 &
      pids+=("$!"); started "$!"
    done
    sleep 1  # the extra slaves must be up before the launcher's ENGAGE (older commands are ignored)
  fi
  # Growth runs engage 2 s after the launcher's own stations are ready: an extra slave that learns
  # of the ENGAGE late (discovery of the reliable operator topic) arms after the master moved more
  # than max_resume_jump_m and rightly refuses to follow.
  local engage=()
  if (( extra >= 0 )); then engage=(--no-engage --at 2=engage); fi
  TELEOP_PKI_DIR="$pki" "$BIN/teleop-launch" --scenario "$dir/bench_scenario.yaml" \
    --config "$dir/bench_deployment.yaml" --out "$dir" --domain-id "$DOMAIN" "${engage[@]+"${engage[@]}"}" \
    >"$dir/launch.log" 2>&1 &
  launch=$!; started "$launch"
  local code=0
  wait "$launch" || code=$?
  for k in "${pids[@]+"${pids[@]}"}"; do stop_pid "$k"; done
  if (( probe )); then stop_pid "$probe"; fi
  stop_pid "$sampler"
  if (( code != 0 )); then
    echo "run_latency: $name: teleop-launch exited with $code; see $dir/launch.log" >&2
    tail -5 "$dir/launch.log" >&2 || true
  fi
  "$PYTHON" "$HERE/analyze_run.py" "$dir" --procs "$dir/procs.json" --out "$dir/analysis.json" || true
}

# netns_runs RATE: the stations and the raw chain across the netns hosts (root only)
netns_runs() {
  local rate=$1 dir="$OUT_ROOT/netns_${rate}hz" code=0
  if (( EUID != 0 )); then
    echo "not root: network namespaces need root" >"$OUT_ROOT/netns_skipped.txt"; return 0
  fi
  next_domain
  "$PYTHON" "$HERE/netns_baseline.py" --pingpong "$BIN/teleop_dds_pingpong" --rate-hz "$rate" \
    --duration-s "$BASELINE_S" --domain-id "$DOMAIN" --out "$OUT_ROOT/netns_baseline_${rate}hz.json" \
    >"$OUT_ROOT/netns_baseline_${rate}hz.log" 2>&1 || code=$?
  if (( code == 77 )); then
    tail -1 "$OUT_ROOT/netns_baseline_${rate}hz.log" >"$OUT_ROOT/netns_skipped.txt"; return 0
  elif (( code != 0 )); then
    echo "run_latency: netns baseline at $rate Hz failed ($code); see $OUT_ROOT/netns_baseline_${rate}hz.log" >&2
  fi
  mkdir -p "$dir"
  "$PYTHON" "$HERE/make_run_files.py" --base-deployment "$NETNS_DEPLOYMENT" --rate-hz "$rate" \
    --duration-s "$SYSTEM_S" --domain-id "$DOMAIN" --out-dir "$dir"
  code=0
  "$ROOT/deploy/netns/run.sh" --scenario "$dir/bench_scenario.yaml" --deployment "$dir/bench_deployment.yaml" --open \
    --out "$dir/run" --bin-dir "$BIN" --domain-id "$DOMAIN" --timeout "$((SYSTEM_S + 90))" >"$dir/netns.log" 2>&1 || code=$?
  if (( code != 0 )); then
    echo "run_latency: netns system run at $rate Hz exited with $code; see $dir/netns.log" >&2
  fi
  "$PYTHON" "$HERE/analyze_run.py" "$dir/run" --out "$dir/analysis.json" || true
}

# realtime_deployment FILE: local_open.yaml with every station at SCHED_FIFO 50 and mlockall
realtime_deployment() {
  local rt="{priority: 50, lock_memory: true}"
  printf '%s\n' "base: $OPEN_DEPLOYMENT" "description: local_open.yaml with real-time settings (latency benchmark)" \
    "master_station: {realtime: $rt}" "mapper: {realtime: $rt}" "slave_station: {realtime: $rt}" >"$1"
}

main() {
  mkdir -p "$RESULTS" "$OUT_ROOT"
  build
  echo "run_latency: runs in $OUT_ROOT (quick=$QUICK, domains from $DOMAIN_NEXT)" >&2
  local start_load rate n
  start_load="$(cut -d' ' -f1-3 /proc/loadavg)"
  for rate in $RATES; do
    [[ "$ONLY" == security ]] && break
    baseline "$rate" 1 raw
    baseline "$rate" 2 raw
    baseline "$rate" 2 station
    baseline "$rate" 2 raw system
    system_run "$rate" "system_${rate}hz" -1 "$SYSTEM_S"
    if [[ -f "$OUT_ROOT/system_${rate}hz/master_joint_state.csv" ]]; then
      system_run "$rate" "replay_${rate}hz" -1 "$SYSTEM_S" "$OUT_ROOT/system_${rate}hz"
    fi
  done
  # DDS Security's cost: the same run with the open deployment, next to the secured one above.
  # And the raw chain with the same deployments, governance and protection (the runs' own
  # deployment copies), so that the system's overhead is set against the same cryptography.
  for rate in $SECURITY_RATES; do
    if [[ "$ONLY" == security ]]; then system_run "$rate" "system_${rate}hz" -1 "$SYSTEM_S"; fi
    system_run "$rate" "open_${rate}hz" -1 "$SYSTEM_S" "" "$OPEN_DEPLOYMENT"
    system_run "$rate" "sign_${rate}hz" -1 "$SYSTEM_S" "" "$BASE_DEPLOYMENT" sign
    raw_secured_run "$rate" "raw_open_${rate}hz" "$OUT_ROOT/open_${rate}hz/bench_deployment.yaml" "$TELEOP_PKI_DIR"
    raw_secured_run "$rate" "raw_sign_${rate}hz" "$OUT_ROOT/sign_${rate}hz/bench_deployment.yaml" "$OUT_ROOT/pki_sign"
    raw_secured_run "$rate" "raw_encrypt_${rate}hz" "$OUT_ROOT/system_${rate}hz/bench_deployment.yaml" "$TELEOP_PKI_DIR"
  done
  if [[ "$ONLY" == security ]]; then
    "$PYTHON" "$HERE/security_compare.py" --out-root "$OUT_ROOT" --rates "$SECURITY_RATES" \
      --command "ONLY=security bench/latency/run_latency.sh${1:+ $1}" --out-json "$RESULTS/security.json" \
      --out-md "$RESULTS/security.md"
    echo "run_latency: wrote $RESULTS/security.json and $RESULTS/security.md" >&2
    return 0
  fi
  # Real-time settings: the open run above with SCHED_FIFO and mlockall on every station.
  realtime_deployment "$OUT_ROOT/realtime_open.yaml"
  for rate in $REALTIME_RATES; do
    system_run "$rate" "realtime_${rate}hz" -1 "$SYSTEM_S" "" "$OUT_ROOT/realtime_open.yaml"
  done
  for rate in $NETNS_RATES; do
    netns_runs "$rate"
  done
  # A secured growth deployment brings its own identities (slave2..slave8) and so its own PKI.
  local growth_pki="$TELEOP_PKI_DIR"
  if [[ -n "$GROWTH_RATES" ]] && [[ "$("$PYTHON" -c 'import sys; sys.path.insert(0, sys.argv[1]); import deployment_file as d
v, _ = d.lookup(sys.argv[2], ("transport", "security")); print("open" if v == "open" else "secured")' \
      "$ROOT/deploy" "$GROWTH_DEPLOYMENT")" == secured ]]; then
    growth_pki="$GROWTH_PKI_DIR"
    if [[ ! -f "$growth_pki/identity_crl.pem" ]]; then
      "$ROOT/deploy/security/make_pki.sh" "$growth_pki" --deployment "$GROWTH_DEPLOYMENT" >/dev/null
    fi
  fi
  for rate in $GROWTH_RATES; do
    for n in $GROWTH_COUNTS; do
      system_run "$rate" "growth_${rate}hz_${n}slaves" "$((n - 1))" "$GROWTH_S" "" "$GROWTH_DEPLOYMENT" "" "$growth_pki"
    done
  done
  local args=(--out-root "$OUT_ROOT" --rates "$RATES" --growth-rates "$GROWTH_RATES" --growth-counts "$GROWTH_COUNTS"
              --netns-rates "$NETNS_RATES" --realtime-rates "$REALTIME_RATES" --growth-deployment "$GROWTH_DEPLOYMENT"
              --load-before "$start_load" --load-after "$(cut -d' ' -f1-3 /proc/loadavg)"
              --command "bench/latency/run_latency.sh${1:+ $1}"
              --out-json "$RESULTS/latency.json" --out-md "$RESULTS/latency.md")
  "$PYTHON" "$HERE/summarize.py" "${args[@]}"
  "$PYTHON" "$HERE/security_compare.py" --out-root "$OUT_ROOT" --rates "$SECURITY_RATES" \
    --command "bench/latency/run_latency.sh${1:+ $1}" --out-json "$RESULTS/security.json" --out-md "$RESULTS/security.md" || true
  echo "run_latency: wrote $RESULTS/latency.json and $RESULTS/latency.md" >&2
}

main "$@"
