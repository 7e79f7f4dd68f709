#!/usr/bin/env bash
# teleop-shm-clean DOMAIN removes that domain's Fast DDS port files no process maps, and leaves
# a port file a live process maps and the files of other domains. Usage: shm_clean_test.sh EXE
set -euo pipefail
exe=$1
shm=/dev/shm
# Domain 231: ports 7400 + 250 * 231 = 65150 .. 65399; 65149 is domain 230's last port.
unused=(fastrtps_port65150 fastrtps_port65150_el sem.fastrtps_port65150_mutex fastrtps_port65399)
held=fastrtps_port65151
other=fastrtps_port65149
holder=
cleanup() {
  if [[ -n "$holder" ]]; then kill "$holder" 2>/dev/null || true; wait "$holder" 2>/dev/null || true; fi
  rm -f "${unused[@]/#/$shm/}" "$shm/$held" "$shm/$other"
}
trap cleanup EXIT
for f in "${unused[@]}" "$other"; do : >"$shm/$f"; done
head -c 4096 /dev/zero >"$shm/$held"
# A live process maps the held segment, as a running participant does.
/usr/bin/python3 -c "
import mmap, sys, time
f = open('$shm/$held', 'r+b'); m = mmap.mmap(f.fileno(), 4096)
print('mapped', flush=True); time.sleep(60)" >"${TMPDIR:-/tmp}/shm_clean_holder.$$" &
holder=$!
for _ in $(seq 50); do grep -qs mapped "${TMPDIR:-/tmp}/shm_clean_holder.$$" && break; sleep 0.1; done
rm -f "${TMPDIR:-/tmp}/shm_clean_holder.$$"

out=$("$exe" 231)
echo "$out"
fail=0
for f in "${unused[@]}"; do
  if [[ -e "$shm/$f" ]]; then echo "FAIL: unused $f was left"; fail=1; fi
done
[[ -e "$shm/$held" ]] || { echo "FAIL: $held, mapped by pid $holder, was removed"; fail=1; }
[[ -e "$shm/$other" ]] || { echo "FAIL: $other (domain 230) was removed"; fail=1; }
[[ "$out" == *"removed 4 "* ]] || { echo "FAIL: expected 'removed 4', got: $out"; fail=1; }
if "$exe" 233 >/dev/null 2>&1; then echo "FAIL: domain 233 (out of range) was accepted"; fail=1; fi
exit $fail
