#!/usr/bin/python3
"""tools/ch6_start_search.py (issue 25): a small grid on jvlc_plus_x gives one line per feasible start
and the scenario's own start, the JSON holds every start with its metrics, the scenario's start
(chosen by this search) is feasible, a start whose extended Jacobian is singular on the sphere
(the former one) is told so, and a bad grid exits 2.
usage: ch6_start_search_test.py SOURCE_DIR OFFLINE_EXE"""
import json
import os
import subprocess
import sys
import tempfile

source, offline = sys.argv[1], sys.argv[2]
tool = os.path.join(source, "tools", "ch6_start_search.py")
scenario = os.path.join(source, "config", "scenarios", "jvlc_plus_x.yaml")
failures = []
with tempfile.TemporaryDirectory() as tmp:
    out = os.path.join(tmp, "search.json")
    done = subprocess.run(["/usr/bin/python3", tool, "--scenario", scenario, "--offline", offline,
                           "--grid", "q3=-120:60:180", "--grid", "q4=60:120:60", "--grid", "q6=30:45:15",
                           "--json", out], capture_output=True, text=True, timeout=120)
    if done.returncode != 0:
        failures.append(f"exit {done.returncode}: {done.stderr}")
    else:
        results = json.load(open(out))["results"]
        starts = {tuple(r["start_deg"]): r for r in results}
        if len(results) != 8:
            failures.append(f"{len(results)} starts in the JSON, expected the 2 x 2 x 2 grid")
        own = starts.get((0, 0, -120, 60, 0, 30, 0))
        if not own or own["problems"]:
            failures.append(f"the scenario's start is not feasible: {own}")
        former = starts.get((0, 0, 60, 120, 0, 45, 0))
        if not former or "extended J singular" not in former["problems"]:
            failures.append(f"the former start is not told singular on the sphere: {former}")
        if "(the scenario's start)" not in done.stdout or "| feasible |" not in done.stdout:
            failures.append("table without the scenario's line or a feasible row:\n" + done.stdout)
    bad = subprocess.run(["/usr/bin/python3", tool, "--scenario", scenario, "--offline", offline, "--grid", "q9=0:1:1"],
                         capture_output=True, text=True, timeout=60)
    if bad.returncode != 2 or "joint 1..7" not in bad.stderr:
        failures.append(f"a bad grid: exit {bad.returncode}, {bad.stderr}")
for f in failures:
    print("FAIL:", f)
print("ch6_start_search: ok" if not failures else f"{len(failures)} failure(s)")
sys.exit(1 if failures else 0)
