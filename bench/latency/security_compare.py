#!/usr/bin/python3
"""DDS Security's cost: end-to-end latency and CPU per master sample of the secured runs
(system_<rate>hz, config/deployments/local.yaml, streams encrypted; sign_<rate>hz, the same at
protection: sign) next to the open runs (open_<rate>hz, local_open.yaml) of one
bench/latency/run_latency.sh invocation.

    security_compare.py --out-root DIR --rates "100 1000" --command CMD --out-json F --out-md F
"""
import argparse
import json
import os
import platform


def load(path):
    try:
        with open(path, encoding="utf-8") as f:
            return json.load(f)
    except (OSError, ValueError):
        return None


def main():
    p = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    p.add_argument("--out-root", required=True)
    p.add_argument("--rates", required=True)
    p.add_argument("--command", default="")
    p.add_argument("--out-json", required=True)
    p.add_argument("--out-md", required=True)
    a = p.parse_args()
    rows = []
    for rate in a.rates.split():
        secured = load(os.path.join(a.out_root, f"system_{rate}hz", "analysis.json"))
        opened = load(os.path.join(a.out_root, f"open_{rate}hz", "analysis.json"))
        signed = load(os.path.join(a.out_root, f"sign_{rate}hz", "analysis.json"))
        rows.append({"rate_hz": int(rate), "secured": secured, "sign": signed, "open": opened})
    result = {"command": a.command, "machine": f"{platform.node()} {platform.machine()}, {os.cpu_count()} CPUs",
              "runs": rows}
    with open(a.out_json, "w", encoding="utf-8") as f:
        json.dump(result, f, indent=2)
    lines = ["# DDS Security: secured vs open (same run_latency.sh invocation)", "",
             f"Command: `{a.command}`; machine: {result['machine']}.", "",
             "| rate [Hz] | protection | e2e p50 [us] | e2e p99 [us] | CPU per master sample [us] | lost |",
             "|---|---|---|---|---|---|"]
    for r in rows:
        for kind in ("open", "sign", "secured"):
            run = r[kind]
            if not run:
                lines.append(f"| {r['rate_hz']} | {kind} | (no run) | | | |")
                continue
            cost = run.get("cpu_us_per_master_sample", {})
            total = round(sum(v for v in cost.values() if v is not None), 1) if cost else None
            e = run["e2e"]
            label = {"secured": "encrypt", "sign": "sign"}.get(kind, kind)
            lost = run.get("lost", "")
            lines.append(f"| {r['rate_hz']} | {label} | {e['p50_us']} | {e['p99_us']} | {total} | {lost} |")
    with open(a.out_md, "w", encoding="utf-8") as f:
        f.write("\n".join(lines) + "\n")
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
