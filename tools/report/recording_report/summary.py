"""summary.json (stable keys, docs/report.md) and summary.md (the same, for people)."""
import json
import math
import os


def _clean(value):
    """JSON without NaN/inf (null instead), so strict parsers accept the file."""
    if isinstance(value, float):
        return value if math.isfinite(value) else None
    if isinstance(value, dict):
        return {str(k): _clean(v) for k, v in value.items()}
    if isinstance(value, (list, tuple)):
        return [_clean(v) for v in value]
    return value


def write_json(summary, path):
    with open(path, "w", encoding="utf-8") as stream:
        json.dump(_clean(summary), stream, indent=2, sort_keys=False)
        stream.write("\n")


def _mm(value):
    return "n/a" if value is None else f"{value * 1e3:.3f} mm"


def _num(value, unit, scale=1.0, digits=4):
    return "n/a" if value is None else f"{value * scale:.{digits}g} {unit}"


def markdown(summary):
    s = summary
    sc = s["scenario"]
    lines = [f"# Run report: {sc['name']}", ""]
    if sc["seed_reference"]:
        lines += [f"Seed reference: {sc['seed_reference']}. ", ""]
    lines += [f"Recording: `{s['recording']}`; duration {_num(s['duration_s'], 's')}; "
              f"constraint: {sc['constraint']}.", ""]
    security = s.get("security") or {}
    if security.get("unsecured_stations"):
        lines += ["**UNSECURED**: " + ", ".join(security["unsecured_stations"])
                  + " ran without DDS Security (an open deployment: anyone who could reach its "
                  "transport could read and command it).", ""]
    elif security.get("known"):
        lines += ["Every station ran with DDS Security.", ""]
    lines += ["## Tracking errors", "",
              "| arm | compared | samples | max | RMS | max abs X / Y / Z |",
              "|---|---|---|---|---|---|"]

    def row(label, compared, t):
        axes = " / ".join(_mm(v) for v in t["max_abs_axis_m"])
        return f"| {label} | {compared} | {t['samples']} | {_mm(t['max_m'])} | {_mm(t['rms_m'])} | {axes} |"

    lines.append(row("master (WAM)", "actual vs desired EE", s["master_tracking"]))
    lines.append(row("slave (Titan)", "EE vs target of the command followed", s["slave_tracking"]))
    st = s["slave_tracking"]
    lines += ["", f"Slave orientation error: max {_num(st['orientation_max_rad'], 'deg', 180 / math.pi)}, "
                  f"RMS {_num(st['orientation_rms_rad'], 'deg', 180 / math.pi)}; "
                  f"{st['unmatched_samples']} slave samples matched no recorded command "
                  f"({st['before_first_command_samples']} before the slave followed any).", ""]
    m = s["mapping_path"]
    lines += ["## Mapping path (slave EE displacement vs C * S_R_M * master EE displacement)", "",
              f"Scale C = {m['scale_translation']:g}; engaged segments {s['engaged_segments']} "
              f"({m['segments_evaluated']} evaluated, {m['samples']} slave samples).", "",
              "| check | max | RMS |", "|---|---|---|",
              f"| at matching source times (includes the slave's lag) | {_mm(m['max_m'])} | {_mm(m['rms_m'])} |",
              f"| distance to the mapped master path (lag-free) | {_mm(m['lag_free_max_m'])} | {_mm(m['lag_free_rms_m'])} |",
              "", "## Constraints", "",
              f"Active: {s['constraints']['active']} (from {s['constraints']['active_from']}).", "",
              "| constraint | source | threshold | bound | min | max | exceeded | by | after first feasible |",
              "|---|---|---|---|---|---|---|---|---|"]
    for name in ("joint_volume", "obstacle", "joint_limit"):
        c = s["constraints"][name]
        scale, unit = (180 / math.pi, "deg") if c["unit"] == "rad" else (1.0, "m")
        if not c["available"]:
            lines.append(f"| {name} | not recorded | {_num(c['threshold'], unit, scale)} | {c['bound']} | | | | | |")
            continue
        exceeded = "yes" if c["exceeded"] else "no"
        lines.append(f"| {name} | {c['source']} | {_num(c['threshold'], unit, scale)} | {c['bound']} | "
                     f"{_num(c['min_value'], unit, scale)} | {_num(c['max_value'], unit, scale)} | "
                     f"{exceeded} | {_num(c['exceeded_by'], unit, scale)} | "
                     f"{_num(c['exceeded_after_feasible_by'], unit, scale)} |")
    lat = s["latency"]
    lines += ["", "## End-to-end latency (master sample to slave command applied)", "",
              f"{lat['samples']} samples: p50 {_num(lat['p50_ms'], 'ms')}, p90 {_num(lat['p90_ms'], 'ms')}, "
              f"p99 {_num(lat['p99_ms'], 'ms')}, max {_num(lat['max_ms'], 'ms')}.", "",
              "## Samples", "", "| stream | samples | lost (seq gaps) | duplicates | out of order |",
              "|---|---|---|---|---|"]
    c = s["counts"]
    for label, key in (("master joint state", "master"), ("slave joint state", "slave"),
                       ("cartesian command", "commands")):
        samples = c["master_samples" if key == "master" else "slave_samples" if key == "slave" else "commands"]
        lines.append(f"| {label} | {samples} | {c[key + '_lost']} | {c[key + '_duplicates']} | "
                     f"{c[key + '_out_of_order']} |")
    lines += ["", f"Engaged commands {c['engaged_commands']}, latency samples {c['latency_samples']}, "
                  f"status samples {c['status_samples']}.", ""]
    excluded = c.get("nonfinite_rows_excluded") or {}
    if excluded:
        lines += ["Rejected samples (non-finite values), left out of every statistic: "
                  + ", ".join(f"{name} {n}" for name, n in sorted(excluded.items())) + ".", ""]
    if s["exit_codes"]:
        lines += ["Station exit codes: " + ", ".join(f"{k} {v}" for k, v in s["exit_codes"].items()) + ".", ""]
    if s["figures"]:
        lines += ["## Figures", ""] + [f"![{f}]({f})" for f in s["figures"]] + [""]
    if s["warnings"]:
        lines += ["## Warnings", ""] + [f"- {w}" for w in s["warnings"]] + [""]
    return "\n".join(lines)


def write_markdown(summary, path):
    with open(path, "w", encoding="utf-8") as stream:
        stream.write(markdown(summary))


def write_all(summary, out_dir):
    write_json(summary, os.path.join(out_dir, "summary.json"))
    write_markdown(summary, os.path.join(out_dir, "summary.md"))
