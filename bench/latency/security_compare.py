#!/usr/bin/python3
"""DDS Security's cost: end-to-end latency and CPU per master sample of the secured runs
(system_<rate>hz, config/deployments/local.yaml, streams encrypted; sign_<rate>hz, the same at
protection: sign) next to the open runs (open_<rate>hz, local_open.yaml) of one
bench/latency/run_latency.sh invocation, and the raw 2-hop chain of the system's shape
(teleop_dds_pingpong --config: raw_open/raw_sign/raw_encrypt_<rate>hz.json) joined with the same
three deployments (governance, protection, permissions): the system's overhead against the same
cryptography.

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


def _us(value):
    return "-" if value is None else f"{value:.0f}"


def main():
    p = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    p.add_argument("--out-root", required=True)
    p.add_argument("--rates", required=True)
    p.add_argument("--command", default="")
    p.add_argument("--out-json", required=True)
    p.add_argument("--out-md", required=True)
    p.add_argument("--load", default="", help="the machine's load during the runs, for the header")
    a = p.parse_args()
    rows = []
    for rate in a.rates.split():
        secured = load(os.path.join(a.out_root, f"system_{rate}hz", "analysis.json"))
        opened = load(os.path.join(a.out_root, f"open_{rate}hz", "analysis.json"))
        signed = load(os.path.join(a.out_root, f"sign_{rate}hz", "analysis.json"))
        raw = {kind: load(os.path.join(a.out_root, f"raw_{kind}_{rate}hz.json")) for kind in ("open", "sign", "encrypt")}
        rows.append({"rate_hz": int(rate), "secured": secured, "sign": signed, "open": opened, "raw": raw})
    result = {"command": a.command, "machine": f"{platform.node()} {platform.machine()}, {os.cpu_count()} CPUs",
              "runs": rows}
    with open(a.out_json, "w", encoding="utf-8") as f:
        json.dump(result, f, indent=2)
    lines = ["# DDS Security: secured vs open (same run_latency.sh invocation)", "",
             f"Command: `{a.command}`; machine: {result['machine']}."
             + (f" Load: {a.load}." if a.load else ""), "",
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
            lines.append(f"| {r['rate_hz']} | {label} | {_us(e['p50_us'])} | {_us(e['p99_us'])} | {total} | {lost} |")
    lines += ["", "The raw 2-hop chain (source -> relay -> sink with the sink's feedback and an observer, Fast DDS "
              "listeners, no station work) joined with the same deployments, against the system:", "",
              "| rate [Hz] | protection | raw p50 / p99 [us] | system p50 / p99 [us] | system - raw p50 [us] | raw lost |",
              "|---|---|---|---|---|---|"]
    for r in rows:
        for kind, system_kind in (("open", "open"), ("sign", "sign"), ("encrypt", "secured")):
            raw, system = r["raw"].get(kind), r[system_kind]
            if not raw:
                lines.append(f"| {r['rate_hz']} | {kind} | (no run) | | | |")
                continue
            lat = raw["latency"]
            sys_text, diff = "(no run)", ""
            if system:
                e = system["e2e"]
                sys_text = f"{_us(e['p50_us'])} / {_us(e['p99_us'])}"
                if e.get("p50_us") is not None:
                    diff = f"{e['p50_us'] - lat['p50_us']:.0f}"
            lines.append(f"| {r['rate_hz']} | {kind} | {lat['p50_us']:.0f} / {lat['p99_us']:.0f} | {sys_text} | {diff} | "
                         f"{raw.get('lost', '')} |")
    with open(a.out_md, "w", encoding="utf-8") as f:
        f.write("\n".join(lines) + "\n")
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
