#!/usr/bin/python3
"""tools/ch6_start_search.py (issue 25): a small grid on jvlc_plus_x gives one line per feasible start
and the scenario's own start, the JSON holds every start with its metrics, the scenario's start
(chosen by this search) is feasible, a start whose extended Jacobian is singular on the sphere
(the former one) is told so, and a bad grid exits 2; --set tries constraint-file values (a stiffer EE gain, a smaller error) and
refuses a key the file does not have. The obstacle centre search places the centre
so that the avoiding point starts the asked depth inside the sphere. tools/ch6_slave_start_search.py
on titan_kinematic_jvlc_plus_x: the scenario's Titan start (chosen by it) is feasible with a Titan
error about the seed's 0.5 mm (under 0.6 mm offline, kinematic), titan.yaml's initial pose is told near singular,
and a bad grid exits 2.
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
    # Gains tried as values too: each --set value is a run of its own, the files' own one among them.
    out = os.path.join(tmp, "gains.json")
    done = subprocess.run(["/usr/bin/python3", tool, "--scenario", scenario, "--offline", offline,
                           "--set", "position_gain=100,1000", "--json", out], capture_output=True, text=True, timeout=60)
    if done.returncode not in (0, 1):
        failures.append(f"--set: exit {done.returncode}: {done.stderr}")
    else:
        results = json.load(open(out))["results"]
        gains = sorted(r.get("settings", {}).get("position_gain", 0) for r in results)
        errors = {r.get("settings", {}).get("position_gain", 0): r["max_error_mm"] for r in results}
        if gains != [0, 100, 1000]:
            failures.append(f"--set runs: {gains}, expected the files' and 100, 1000")
        elif not errors[100] > errors[1000]:
            failures.append(f"a stiffer EE gain did not lower the error: {errors}")
    bad = subprocess.run(["/usr/bin/python3", tool, "--scenario", scenario, "--offline", offline, "--set", "no_such_key=1"],
                         capture_output=True, text=True, timeout=60)
    if bad.returncode != 2 or "no_such_key" not in bad.stderr:
        failures.append(f"--set of an unknown key: exit {bad.returncode}, {bad.stderr}")
    # The obstacle's centre placed from the start: 2 and 14 mm inside, two directions.
    out = os.path.join(tmp, "obstacle.json")
    obstacle = os.path.join(source, "config", "scenarios", "obstacle_plus_z.yaml")
    done = subprocess.run(["/usr/bin/python3", tool, "--scenario", obstacle, "--offline", offline,
                           "--centre-depth", "2:14:12", "--centre-directions", "4", "--json", out],
                          capture_output=True, text=True, timeout=120)
    if done.returncode not in (0, 1):
        failures.append(f"obstacle centre search: exit {done.returncode}: {done.stderr}")
    else:
        placed = [r for r in json.load(open(out))["results"] if "centre_base" in r]
        depths = sorted({r["start_depth_mm"] for r in placed})
        if not placed or len(placed) % 2 or [round(d) for d in depths] != [2, 14]:
            failures.append(f"{len(placed)} placed centres at depths {depths}, expected each direction at 2 and 14 mm")
        for r in placed:
            if abs(r["start_distance_mm"] - (203.2 - r["start_depth_mm"])) > 2.0:  # one cycle's motion
                failures.append(f"the point starts at {r['start_distance_mm']:.1f} mm, {r['start_depth_mm']} mm deep asked")
    slave_tool = os.path.join(source, "tools", "ch6_slave_start_search.py")
    titan = os.path.join(source, "config", "scenarios", "titan_kinematic_jvlc_plus_x.yaml")
    out = os.path.join(tmp, "titan.json")
    done = subprocess.run(["/usr/bin/python3", slave_tool, "--scenario", titan, "--offline", offline,
                           "--grid", "j2=45:60:15", "--json", out], capture_output=True, text=True, timeout=120)
    if done.returncode != 0:
        failures.append(f"slave start search: exit {done.returncode}: {done.stderr}")
    else:
        starts = {tuple(r["start_deg"]): r for r in json.load(open(out))["results"]}
        own = starts.get((0, 60, -120, 75, 0, 0))
        if not own or own["problems"] or own["max_error_mm"] >= 0.6:
            failures.append(f"the scenario's Titan start: {own}")
        robot = starts.get((0, 45, -90, 45, 0, 0))
        if not robot or "near singular" not in robot["problems"]:
            failures.append(f"titan.yaml's start not told near singular: {robot}")
        if "(the scenario's start)" not in done.stdout:
            failures.append("no line for the scenario's start:\n" + done.stdout)
    bad = subprocess.run(["/usr/bin/python3", slave_tool, "--scenario", titan, "--offline", offline, "--grid", "j7=0:1:1"],
                         capture_output=True, text=True, timeout=60)
    if bad.returncode != 2 or "joint 1..6" not in bad.stderr:
        failures.append(f"a bad Titan grid: exit {bad.returncode}, {bad.stderr}")
for f in failures:
    print("FAIL:", f)
print("ch6_start_search: ok" if not failures else f"{len(failures)} failure(s)")
sys.exit(1 if failures else 0)
