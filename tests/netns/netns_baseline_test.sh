#!/usr/bin/env bash
# bench/latency/netns_baseline.py, the raw chain across the netns hosts of the latency benchmark:
# a short run must place the source and relay on the master host and the sink on the slave host,
# deliver the samples over the veths, and leave no namespace behind. Exit 77 (skipped) when not
# root or without network namespaces.
#   netns_baseline_test.sh SOURCE_DIR PINGPONG OUT_DIR
set -uo pipefail
source_dir="$1" pingpong="$2" out="$3"
mkdir -p "$out"
script="$source_dir/bench/latency/netns_baseline.py"
"$script" --help >/dev/null || { echo "FAIL --help"; exit 1; }
"$script" --pingpong "$pingpong" --rate-hz 200 --duration-s 2 --out "$out/result.json" >"$out/run.log" 2>&1
code=$?
cat "$out/run.log"
if (( code == 77 )); then echo "SKIPPED: $(tail -1 "$out/run.log")"; exit 77; fi
if (( code != 0 )); then echo "FAIL: netns_baseline.py exited with $code"; exit 1; fi
tag=$(sed -n 's/.*namespaces: \(tl[0-9]*\)_master.*/\1/p' "$out/run.log" | head -1)
/usr/bin/python3 - "$out/result.json" "$tag" <<'PY' || exit 1
import json, sys
result, tag = json.load(open(sys.argv[1])), sys.argv[2]
want = {"source": f"{tag}_master", "relay": f"{tag}_master", "sink": f"{tag}_slave"}
problems = []
if not tag or result.get("netns") != want:
    problems.append(f"placement {result.get('netns')}, expected {want}")
if result["received"] < 0.9 * result["sent"]:
    problems.append(f"sink took {result['received']} of {result['sent']}")
print("FAIL " + "; ".join(problems) if problems else f"PASS placement {want}, {result['received']} of {result['sent']}")
sys.exit(1 if problems else 0)
PY
if ip netns list | grep -q "^${tag}_"; then echo "FAIL namespaces of the run left: $(ip netns list | grep "^${tag}_")"; exit 1; fi
echo "PASS no namespace left"
