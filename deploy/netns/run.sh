#!/usr/bin/env bash
# Runs a scenario with the master station, mapper and slave station on three separate "hosts":
# Linux network namespaces joined by veth links to a bridge, over UDPv4 only. See
# docs/deployment.md ("Test bed: network namespaces") and --help.
set -euo pipefail

here="$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)"
root="$(cd "$here/../.." && pwd)"
readonly SKIP=77  # ctest SKIP_RETURN_CODE, automake's "skipped"

usage() {
  cat <<EOF
Usage: deploy/netns/run.sh --scenario FILE --out DIR [options]

Creates four network namespaces (bridge, master host 10.200.0.1, slave host 10.200.0.2, console
host 10.200.0.3), runs teleop-launch in the console host with each station wrapped into its
host's namespace, UDPv4 only (no shared memory), leaves the recordings in DIR, and always removes
the namespaces, the processes left in them and the /dev/shm/fastrtps_* files the run created.

Options:
  --scenario FILE         scenario file (config/scenarios/*.yaml)               [required]
  --out DIR               run folder for recordings, logs and per-host files    [required]
  --placement P           host of the mapper: master | slave                    [master]
  --delay-ms D            one-way delay added to the master-host <-> slave-host link [ms]
  --jitter-ms J           jitter around the delay (uniform +- J) [ms]           [0]
  --loss-pct P            datagram loss on that link [%]                        [0]
  --seed S                seed of the built-in impairment                       [1]
  --impairment MODE       auto | netem | builtin: netem on the veths if the kernel has it
                          (auto tries it first), else the transport's built-in impairment
  --kill-mapper-at S      SIGKILL the mapper S seconds after the engage
  --restart-mapper-at S   start it again S seconds after the engage (needs --kill-mapper-at)
  --domain-id N           DDS domain id                                         [deployment's]
  --discovery D           multicast | unicast | server: Fast DDS profile file
                          config/dds/udp_multicast.xml, unicast_peers.xml or
                          discovery_server_client.xml (server: runs 'fastdds discovery' on the
                          console host)                                         [multicast]
  --bin-dir DIR           folder of teleop-launch and the stations              [build/bin]
  --intruder PROBE        also run PROBE (tests/security's security_probe) on the console host
                          without credentials (security: open) 2 s after the start: it writes
                          every topic for 3 s, then reads every topic for 3 s; its reports go
                          to DIR/intruder_write.json and DIR/intruder_read.json
  --timeout S             stop the run (and tear down) after S seconds; keep it below any
                          outer timeout (ctest kills with SIGKILL, which no trap survives) [120]
  -h, --help              this text

Exit codes: 0 run ok; 1 run failed (teleop-launch's code); 2 bad arguments; $SKIP not root,
'ip netns' unusable, or an impairment that neither netem nor the built-in transport can apply.

Example:
  sudo deploy/netns/run.sh --scenario config/scenarios/demo.yaml --out /tmp/netns_run \\
       --placement slave --delay-ms 50 --jitter-ms 10 --loss-pct 5
EOF
}

die() { echo "run.sh: $*" >&2; exit 2; }
skip() { echo "run.sh: SKIP: $*" >&2; exit "$SKIP"; }
log() { echo "[netns] $*"; }

scenario="" out="" placement="master" delay_ms="" jitter_ms="0" loss_pct="0" seed="1"
impairment_mode="auto" kill_at="" restart_at="" domain_id="" discovery="multicast" timeout_s="120" intruder=""
bin_dir="${TELEOP_BIN_DIR:-$root/build/bin}"
while (($#)); do
  case "$1" in
    -h|--help) usage; exit 0 ;;
    --scenario|--out|--placement|--delay-ms|--jitter-ms|--loss-pct|--seed|--impairment|--kill-mapper-at|\
    --restart-mapper-at|--domain-id|--discovery|--bin-dir|--timeout|--intruder)
      (($# >= 2)) || die "$1 needs a value (--help)"
      case "$1" in
        --scenario) scenario="$2" ;; --out) out="$2" ;; --placement) placement="$2" ;;
        --delay-ms) delay_ms="$2" ;; --jitter-ms) jitter_ms="$2" ;; --loss-pct) loss_pct="$2" ;;
        --seed) seed="$2" ;; --impairment) impairment_mode="$2" ;; --kill-mapper-at) kill_at="$2" ;;
        --restart-mapper-at) restart_at="$2" ;; --domain-id) domain_id="$2" ;;
        --discovery) discovery="$2" ;; --bin-dir) bin_dir="$2" ;; --timeout) timeout_s="$2" ;;
        --intruder) intruder="$2" ;;
      esac
      shift 2 ;;
    *) die "unknown argument '$1' (--help)" ;;
  esac
done

number='^[0-9]+([.][0-9]+)?$'
[[ -n "$scenario" && -n "$out" ]] || die "--scenario and --out are required (--help)"
[[ -f "$scenario" ]] || die "scenario file '$scenario' not found"
[[ "$placement" == master || "$placement" == slave ]] || die "--placement must be master or slave"
[[ "$discovery" =~ ^(multicast|unicast|server)$ ]] || die "--discovery must be multicast, unicast or server"
[[ "$impairment_mode" =~ ^(auto|netem|builtin)$ ]] || die "--impairment must be auto, netem or builtin"
for pair in "delay-ms:$delay_ms" "jitter-ms:$jitter_ms" "loss-pct:$loss_pct" "kill-mapper-at:$kill_at" \
            "restart-mapper-at:$restart_at"; do
  value="${pair#*:}"
  [[ -z "$value" || "$value" =~ $number ]] || die "--${pair%%:*} '$value' is not a non-negative number"
done
[[ "$seed" =~ ^[0-9]+$ ]] || die "--seed must be a non-negative integer"
[[ "$timeout_s" =~ ^[0-9]+$ && "$timeout_s" -gt 0 ]] || die "--timeout must be a positive integer [s]"
[[ -z "$domain_id" || "$domain_id" =~ ^[0-9]+$ ]] || die "--domain-id must be an integer 0..232"
[[ -z "$restart_at" || -n "$kill_at" ]] || die "--restart-mapper-at needs --kill-mapper-at"
[[ -z "$intruder" || -x "$intruder" ]] || die "--intruder '$intruder' is not an executable"
# Jitter or loss alone impair the link too (with no added delay).
if [[ -z "$delay_ms" && ( "$jitter_ms" != 0 || "$loss_pct" != 0 ) ]]; then delay_ms=0; fi
impaired=0
[[ -n "$delay_ms" ]] && impaired=1
[[ "$out" != *[[:space:]]* ]] || die "--out must not contain white space (teleop-launch --wrap splits on it)"
for exe in teleop-launch teleop-master teleop-mapper teleop-slave; do
  [[ -x "$bin_dir/$exe" ]] || die "$bin_dir/$exe not found: build first (cmake --build build) or pass --bin-dir"
done

[[ "$(id -u)" -eq 0 ]] || skip "network namespaces need root (run with sudo)"
ip_cmd="$(command -v ip || true)"
[[ -n "$ip_cmd" ]] || skip "the 'ip' command (iproute2) is not installed"

mkdir -p "$out"
out="$(cd "$out" && pwd)"
scenario="$(cd "$(dirname "$scenario")" && pwd)/$(basename "$scenario")"

# --- names: unique per run ($$), so parallel runs do not collide -------------------------------
tag="tl$$"
ns_br="${tag}_br" ns_master="${tag}_master" ns_slave="${tag}_slave" ns_console="${tag}_console"
declare -A address=([master]=10.200.0.1 [slave]=10.200.0.2 [console]=10.200.0.3)
created_ns=()
launcher_pid=""
ds_pid=""
shm_before="$(mktemp)"
ls /dev/shm 2>/dev/null | grep -E '^(sem\.)?(fastrtps_|fast_datasharing_)' | sort >"$shm_before" || true

shm_in_use() {  # is /dev/shm/$1 open or mapped by a live process?
  fuser -s "/dev/shm/$1" 2>/dev/null && return 0
  grep -qsF "/dev/shm/$1" /proc/[0-9]*/maps 2>/dev/null
}

stop_pid() {  # stop_pid PID GRACE_S: SIGTERM, then SIGKILL after GRACE_S
  local pid="$1" grace="$2" i
  kill -0 "$pid" 2>/dev/null || return 0
  kill -TERM "$pid" 2>/dev/null || true
  for ((i = 0; i < grace * 10; i++)); do kill -0 "$pid" 2>/dev/null || return 0; sleep 0.1; done
  kill -KILL "$pid" 2>/dev/null || true
}

cleanup() {
  local rc=$? ns pid f
  trap - EXIT INT TERM
  set +e
  [[ -n "$launcher_pid" ]] && stop_pid "$launcher_pid" 10
  if [[ -n "$ds_pid" ]]; then
    # The fastdds wrapper does not pass SIGINT/SIGTERM on: stop the server child by its pid.
    for pid in $(ps -o pid= --ppid "$ds_pid" 2>/dev/null); do stop_pid "$pid" 3; done
    stop_pid "$ds_pid" 3
  fi
  # Whatever still runs in our namespaces was started by this run.
  for ns in "${created_ns[@]}"; do
    for pid in $("$ip_cmd" netns pids "$ns" 2>/dev/null); do stop_pid "$pid" 3; done
  done
  for ns in "${created_ns[@]}"; do "$ip_cmd" netns del "$ns" 2>/dev/null; done
  # Shared-memory files created during this run and held by no live process.
  if [[ -s "$shm_before" || -d /dev/shm ]]; then
    while read -r f; do
      [[ -n "$f" ]] || continue
      shm_in_use "$f" || rm -f "/dev/shm/$f"
    done < <(comm -13 "$shm_before" <(ls /dev/shm 2>/dev/null | grep -E '^(sem\.)?(fastrtps_|fast_datasharing_)' | sort))
  fi
  rm -f "$shm_before"
  ((${#created_ns[@]})) && log "removed namespaces ${created_ns[*]}"
  exit "$rc"
}
trap cleanup EXIT
trap 'echo "[netns] interrupted" >&2; exit 130' INT TERM

# --- stale namespaces ------------------------------------------------------------------------
# A run killed with SIGKILL (e.g. by an outer timeout) cannot tear down. Remove the namespaces of
# such runs: named tl<pid>_*, that pid no longer running, and no process left inside.
for ns in $("$ip_cmd" netns list 2>/dev/null | awk '{print $1}' | grep -E '^tl[0-9]+_(br|master|slave|console)$' || true); do
  owner="${ns#tl}"
  owner="${owner%%_*}"
  kill -0 "$owner" 2>/dev/null && continue
  [[ -z "$("$ip_cmd" netns pids "$ns" 2>/dev/null)" ]] || continue
  "$ip_cmd" netns del "$ns" 2>/dev/null && log "removed stale namespace $ns (run $owner is gone)"
done

# --- network ---------------------------------------------------------------------------------
add_ns() {
  "$ip_cmd" netns add "$1" 2>/dev/null || skip "'ip netns add $1' failed: network namespaces unavailable"
  created_ns+=("$1")
  "$ip_cmd" -n "$1" link set lo up
}
add_ns "$ns_br"
"$ip_cmd" -n "$ns_br" link add br0 type bridge || skip "cannot create a bridge in a namespace"
# Flood multicast to every port: SIMPLE discovery sends to 239.255.0.1 and nobody joins IGMP-wise
# on a quiet bridge.
"$ip_cmd" -n "$ns_br" link set br0 type bridge mcast_snooping 0
"$ip_cmd" -n "$ns_br" link set br0 up
for host in master slave console; do
  ns_var="ns_$host"
  ns="${!ns_var}"
  add_ns "$ns"
  "$ip_cmd" -n "$ns_br" link add "v_$host" type veth peer name eth0 netns "$ns" ||
    skip "cannot create a veth pair into $ns"
  "$ip_cmd" -n "$ns_br" link set "v_$host" master br0 up
  "$ip_cmd" -n "$ns" addr add "${address[$host]}/24" dev eth0
  "$ip_cmd" -n "$ns" link set eth0 up
  # A default route on the only link, so multicast (discovery) has a way out.
  "$ip_cmd" -n "$ns" route add default dev eth0
done
log "namespaces: $ns_master (${address[master]}), $ns_slave (${address[slave]}), $ns_console (${address[console]}), bridge $ns_br"

# --- which participants cross the master-host <-> slave-host link ----------------------------
mapper_ns="$ns_master"
[[ "$placement" == slave ]] && mapper_ns="$ns_slave"
# The built-in impairment acts on what a participant sends, so impair the senders whose
# streams cross the link: mapper on the master host -> the mapper (commands) and the slave
# (joint state, status); mapper on the slave host -> the master station (joint state).
declare -A impair=([master]=0 [mapper]=0 [slave]=0)
if [[ "$placement" == master ]]; then impair[mapper]=1; impair[slave]=1; else impair[master]=1; fi

case "$discovery" in
  multicast) profiles="$root/config/dds/udp_multicast.xml" ;;
  unicast) profiles="$root/config/dds/unicast_peers.xml" ;;
  server) profiles="$root/config/dds/discovery_server_client.xml" ;;
esac
base="$root/config/deployments/netns_mapper_on_${placement}.yaml"
# DDS Security as the deployment says (secured, docs/security.md), except with a discovery server:
# Fast DDS 2.9 cannot secure those runs, so they go open (trusted test bed only).
security="secured"
open_flag=()
if [[ "$discovery" == server ]]; then
  security="open"
  open_flag=(--open)
  log "discovery server: DDS Security off for this run (Fast DDS 2.9 does not combine them)"
fi
make_deployment() {  # make_deployment OUT [impairment args]
  local file="$1"
  shift
  /usr/bin/python3 "$here/make_deployment.py" "$base" "$file" --profiles-file "$profiles" \
    "${open_flag[@]+"${open_flag[@]}"}" "$@"
}

impairment_used="none"
if ((impaired)); then
  netem_ok=0
  if [[ "$impairment_mode" != builtin ]]; then
    if "$ip_cmd" netns exec "$ns_master" tc qdisc add dev eth0 root netem delay 1ms 2>/dev/null; then
      "$ip_cmd" netns exec "$ns_master" tc qdisc del dev eth0 root
      netem_ok=1
    else
      log "tc netem is not available on this kernel"
    fi
  fi
  if ((netem_ok)); then
    impairment_used="netem"
    for ns in "$ns_master" "$ns_slave"; do
      # Egress of each host: every datagram between the two hosts is impaired once per direction.
      "$ip_cmd" netns exec "$ns" tc qdisc add dev eth0 root netem delay "${delay_ms}ms" "${jitter_ms}ms" \
        loss "${loss_pct}%"
    done
  elif [[ "$impairment_mode" == netem ]]; then
    skip "--impairment netem: tc netem is not available on this kernel"
  else
    # Built-in ImpairmentTransport (transport.impairment). Probe with an out-of-range value: a
    # config reader that knows the section rejects the value, one that does not rejects the key.
    probe="$out/.impairment_probe.yaml"
    make_deployment "$probe" --delay-ms 1 --loss-pct 150
    probe_text="$("$ip_cmd" netns exec "$ns_console" timeout 20 "$bin_dir/teleop-slave" --config "$probe" 2>&1 || true)"
    rm -f "$probe"
    if grep -q "loss_pct" <<<"$probe_text"; then
      impairment_used="builtin"
    else
      skip "the built-in impairment is not wired into the deployment reader (transport.impairment rejected: $(grep -m1 -i "impairment" <<<"$probe_text" || echo "${probe_text:0:200}")), and tc netem is unavailable"
    fi
  fi
fi

make_deployment "$out/deployment_console.yaml"
for station in master mapper slave; do
  if [[ "$impairment_used" == builtin && "${impair[$station]}" == 1 ]]; then
    # A different seed per participant, so their loss decisions are independent.
    declare -A seed_offset=([master]=0 [mapper]=1 [slave]=2)
    station_seed=$((seed + ${seed_offset[$station]}))
    make_deployment "$out/deployment_$station.yaml" --delay-ms "$delay_ms" --jitter-ms "$jitter_ms" \
      --loss-pct "$loss_pct" --seed "$station_seed"
  else
    cp "$out/deployment_console.yaml" "$out/deployment_$station.yaml"
  fi
done

if [[ "$discovery" == server ]]; then
  command -v fastdds >/dev/null || skip "--discovery server needs the fastdds tool (fastdds-tools)"
  "$ip_cmd" netns exec "$ns_console" fastdds discovery -i 0 -l "${address[console]}" -p 11811 \
    >"$out/discovery_server.log" 2>&1 &
  ds_pid=$!
  sleep 1
  kill -0 "$ds_pid" 2>/dev/null || { cat "$out/discovery_server.log" >&2; die "the discovery server did not start"; }
  log "discovery server on ${address[console]}:11811 (pid $ds_pid)"
fi

# --- run -------------------------------------------------------------------------------------
launch=("$bin_dir/teleop-launch" --scenario "$scenario" --out "$out" --config "$out/deployment_console.yaml")
[[ -n "$domain_id" ]] && launch+=(--domain-id "$domain_id")
for station in master mapper slave; do
  ns="$ns_master"
  [[ "$station" == slave ]] && ns="$ns_slave"
  [[ "$station" == mapper ]] && ns="$mapper_ns"
  launch+=(--wrap "$station=$here/station_exec.sh $ns $out/deployment_$station.yaml")
done
[[ -n "$kill_at" ]] && launch+=(--at "$kill_at=kill:mapper")
[[ -n "$restart_at" ]] && launch+=(--at "$restart_at=start:mapper")

/usr/bin/python3 - "$out/netns.json" <<EOF
import json, sys
json.dump({
    "placement": "$placement", "discovery": "$discovery", "profiles_file": "$profiles",
    "security": "$security", "intruder": bool("$intruder"),
    "impairment": {"requested": bool($impaired), "mode": "$impairment_used",
                   "delay_ms": float("${delay_ms:-0}"), "jitter_ms": float("$jitter_ms"),
                   "loss_pct": float("$loss_pct"), "seed": $seed,
                   "impaired_participants": [s for s, v in (("master", ${impair[master]}), ("mapper", ${impair[mapper]}), ("slave", ${impair[slave]})) if v and "$impairment_used" == "builtin"]},
    "hosts": {"master": {"namespace": "$ns_master", "address": "${address[master]}", "stations": ["master"] + (["mapper"] if "$placement" == "master" else [])},
              "slave": {"namespace": "$ns_slave", "address": "${address[slave]}", "stations": ["slave"] + (["mapper"] if "$placement" == "slave" else [])},
              "console": {"namespace": "$ns_console", "address": "${address[console]}", "stations": ["teleop-launch (recorder, operator console)"]}},
    "kill_mapper_at_s": ${kill_at:-None}, "restart_mapper_at_s": ${restart_at:-None},
}, open(sys.argv[1], "w"), indent=2)
EOF

log "placement: mapper on the $placement host; discovery: $discovery; impairment: $impairment_used${delay_ms:+ (delay $delay_ms ms, jitter $jitter_ms ms, loss $loss_pct %)}"
"$ip_cmd" netns exec "$ns_console" "${launch[@]}" &
launcher_pid=$!
intruder_pid=""
if [[ -n "$intruder" ]]; then
  # An uncredentialed participant on the console host, on the run's domain: it writes every
  # topic (RESET/ENGAGE, Cartesian commands, joint states, a 'slave holding' Status), then reads.
  /usr/bin/python3 "$here/make_deployment.py" "$base" "$out/deployment_intruder.yaml" --profiles-file "$profiles" \
    --open
  intruder_args=(--config "$out/deployment_intruder.yaml" ${domain_id:+--domain-id "$domain_id"} --seconds 3)
  (
    sleep 2
    "$ip_cmd" netns exec "$ns_console" "$intruder" "${intruder_args[@]}" --write operator_command \
      --write cartesian_command --write slave_joint_state --write master_joint_state --write status \
      2>"$out/intruder.log" | tail -n 1 >"$out/intruder_write.json"
    "$ip_cmd" netns exec "$ns_console" "$intruder" "${intruder_args[@]}" --read \
      2>>"$out/intruder.log" | tail -n 1 >"$out/intruder_read.json"
  ) &
  intruder_pid=$!
  log "intruder (no credentials) on the console host, pid $intruder_pid"
fi
set +e
started=$SECONDS
while kill -0 "$launcher_pid" 2>/dev/null && ((SECONDS - started < timeout_s)); do sleep 0.5; done
if kill -0 "$launcher_pid" 2>/dev/null; then
  echo "[netns] the run did not end within --timeout $timeout_s s: stopping it" >&2
  exit 124  # cleanup stops the launcher and everything in the namespaces
fi
wait "$launcher_pid"
rc=$?
[[ -n "$intruder_pid" ]] && wait "$intruder_pid"
set -e
launcher_pid=""
# Packet counters of each host's link: evidence that the streams crossed the veths.
for host in master slave console; do
  ns_var="ns_$host"
  "$ip_cmd" -n "${!ns_var}" -s -j link show eth0 >"$out/.link_$host.json" 2>/dev/null || echo '[]' >"$out/.link_$host.json"
done
/usr/bin/python3 - "$out" <<'EOF2'
import json, os, sys
out = sys.argv[1]
path = os.path.join(out, "netns.json")
info = json.load(open(path))
info["links"] = {}
for host in ("master", "slave", "console"):
    name = os.path.join(out, ".link_%s.json" % host)
    link = (json.load(open(name)) or [{}])[0]
    stats = link.get("stats64", {})
    info["links"][host] = {"tx_packets": stats.get("tx", {}).get("packets", 0),
                           "rx_packets": stats.get("rx", {}).get("packets", 0),
                           "tx_bytes": stats.get("tx", {}).get("bytes", 0),
                           "rx_bytes": stats.get("rx", {}).get("bytes", 0)}
    os.remove(name)
json.dump(info, open(path, "w"), indent=2)
EOF2
log "teleop-launch exited with $rc; recordings in $out"
exit "$rc"
