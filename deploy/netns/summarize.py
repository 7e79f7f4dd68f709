#!/usr/bin/python3
"""One Markdown table row per run folder of deploy/netns/run.sh (docs/deployment.md,
"Measurements"): placement, discovery, impairment, slave tracking, lag-free mapping error,
latency and stream losses. Runs tools/report/teleop_report.py --no-figures on folders that have no
report/summary.json yet.

    summarize.py DIR...
"""
import json
import os
import subprocess
import sys

ROOT = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))


def row(run_dir):
    summary_path = os.path.join(run_dir, "report", "summary.json")
    if not os.path.exists(summary_path):
        subprocess.run(["/usr/bin/python3", os.path.join(ROOT, "tools/report/teleop_report.py"), run_dir,
                        "--no-figures", "--quiet"], check=True, stderr=subprocess.DEVNULL)
    with open(summary_path, encoding="utf-8") as f:
        s = json.load(f)
    with open(os.path.join(run_dir, "netns.json"), encoding="utf-8") as f:
        n = json.load(f)
    imp = n["impairment"]
    impairment = ("%g / %g / %g (%s)" % (imp["delay_ms"], imp["jitter_ms"], imp["loss_pct"], imp["mode"])
                  if imp["requested"] else "none")
    st, mp, lat, c = s["slave_tracking"], s["mapping_path"], s["latency"], s["counts"]
    mm = lambda v: "-" if v is None else "%.2f" % (v * 1e3)
    ms = lambda v: "-" if v is None else "%.1f" % v
    return "| %s host | %s | %s | %s / %s | %s | %s / %s / %s / %s | %d / %d / %d |" % (
        n["placement"], n["discovery"], impairment, mm(st["max_m"]), mm(st["rms_m"]), mm(mp["lag_free_max_m"]),
        ms(lat["min_ms"]), ms(lat["p50_ms"]), ms(lat["p99_ms"]), ms(lat["max_ms"]),
        c["master_lost"], c["slave_lost"], c["commands_lost"])


if __name__ == "__main__":
    if len(sys.argv) < 2 or sys.argv[1] in ("-h", "--help"):
        print(__doc__)
        sys.exit(0 if len(sys.argv) > 1 else 2)
    print("| mapper on | discovery | delay / jitter / loss [ms, ms, %] | slave tracking max / RMS [mm] | "
          "lag-free max [mm] | latency min / p50 / p99 / max [ms] | lost master / slave / commands |")
    print("|---|---|---|---|---|---|---|")
    for d in sys.argv[1:]:
        if os.path.isdir(d):  # so that DIR/* may list the runs' log files too
            print(row(d))
