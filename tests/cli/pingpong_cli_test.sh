#!/usr/bin/env bash
# teleop_dds_pingpong (the latency benchmark's raw Fast DDS baseline) as run_latency.sh runs it:
# --help, argument errors, a short plain chain and a short run with the system's data flow
# (--shape system: the observer must take every topic, the feedback included).
#   pingpong_cli_test.sh PINGPONG SOURCE_DIR OUT_DIR
set -uo pipefail
pingpong="$1" source_dir="$2" out="$3"
mkdir -p "$out"
failures=0
fail() { echo "FAIL $*"; failures=$((failures + 1)); }
expect() {  # expect CODE TEXT COMMAND...
  local want="$1" text="$2" got
  shift 2
  "$@" >"$out/last.log" 2>&1
  got=$?
  if [[ "$got" == "$want" ]]; then echo "PASS $text (exit $got)"; else
    fail "$text: exit $got, expected $want"; sed 's/^/    /' "$out/last.log"; fi
}
expect 0 "--help" "$pingpong" --help
"$pingpong" --help | grep -q -- "--shape" || fail "--help does not describe --shape"
expect 2 "bad --netns role" "$pingpong" --netns mapper=x --out "$out/x.json"
grep -q "ROLE must be source, relay or sink" "$out/last.log" || fail "bad --netns role: no clear message"
expect 2 "--shape system needs raw and 2 hops" "$pingpong" --shape system --mode station --out "$out/x.json"
grep -q "needs --mode raw and --hops 2" "$out/last.log" || fail "--shape system --mode station: no clear message"

domain=$((200 + RANDOM % 20))
check() {  # check FILE SHAPE: the result of a 2 s run at 200 Hz
  /usr/bin/python3 - "$1" "$2" <<'PY'
import json, sys
result, shape = json.load(open(sys.argv[1])), sys.argv[2]
sent, received, observer = result["sent"], result["received"], result["observer_received"]
problems = []
if result["shape"] != shape:
    problems.append(f"shape {result['shape']}, expected {shape}")
if received < 0.9 * sent or result["latency"]["count"] != received:
    problems.append(f"sink took {received} of {sent}")
if shape == "chain" and observer is not None:
    problems.append(f"a plain chain has no observer, got {observer}")
# The observer reads the two hops and the feedback: about 3 samples per sample sent (the warm-up
# included, which the sink does not count).
if shape == "system" and not (observer is not None and observer >= 2.7 * sent):
    problems.append(f"observer took {observer} samples, expected about 3 x {sent}")
print("; ".join(problems) or f"{shape}: sink {received} of {sent}, observer {observer}")
sys.exit(1 if problems else 0)
PY
}
for shape in chain system; do
  if "$pingpong" --hops 2 --shape "$shape" --rate-hz 200 --duration-s 2 --domain-id "$domain" \
      --out "$out/$shape.json" >"$out/$shape.log" 2>&1; then
    check "$out/$shape.json" "$shape" || fail "$shape run"
  else
    fail "$shape run exited non-zero"; sed 's/^/    /' "$out/$shape.log"
  fi
  domain=$((domain + 1))
done
if (( failures )); then echo "$failures failure(s)"; exit 1; fi
echo "all passed"
