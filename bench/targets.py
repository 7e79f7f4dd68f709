"""The performance targets (issue 13) judged from one run of bench/run.sh.

targets(kinematics_rows, latency) returns one row per target: what was measured and whether it
met the target. The reasons for the misses, and what would close them, are in
docs/benchmarks_latency.md and docs/benchmarks.md; this only says met or missed from the numbers.
"""

E2E_P50_RATIO = 1.3
E2E_P99_RATIO = 1.5
CPU_RATIO = 1.5
GROWTH_RATIO = 1.5
IK_STEP_NS = 600.0
IK_STEP_SPEEDUP = 8.0
POSITION_SPEEDUP = 5.0
STATIONS = ("master", "mapper", "slave")


def _row(target, measured, met):
    return {"target": target, "measured": measured,
            "verdict": "not measured" if met is None else ("met" if met else "missed")}


def _f(value, digits=2):
    return "—" if value is None else f"{value:.{digits}f}"


def _open_rates(latency):
    """(rate row, its open run) for the rates the targets name (100 Hz and 1 kHz) that ran open."""
    for r in latency.get("rates", []):
        if r["rate_hz"] <= 1000 and r.get("open") is not None:
            yield r, r["open"]


def _within_e2e(p50, p99):
    return None if p50 is None or p99 is None else p50 <= E2E_P50_RATIO and p99 <= E2E_P99_RATIO


def _e2e_rows(latency):
    rows = []
    for r, o in _open_rates(latency):
        p50, p99 = o.get("ratio_p50"), o.get("ratio_p99")
        met = _within_e2e(p50, p99)
        rows.append(_row(f"e2e p50 <= {E2E_P50_RATIO}x, p99 <= {E2E_P99_RATIO}x raw 2-hop, {r['rate_hz']:g} Hz, same host",
                         f"open {_f(p50)}x / {_f(p99)}x (system-shaped raw: {_f(o.get('ratio_system_shape_p50'))}x / "
                         f"{_f(o.get('ratio_system_shape_p99'))}x; secured {_f(r.get('overhead_ratio'))}x / "
                         f"{_f(r.get('overhead_ratio_p99'))}x)", met))
    for r in latency.get("netns", []):
        p50, p99 = r.get("overhead_ratio"), r.get("overhead_ratio_p99")
        met = _within_e2e(p50, p99)
        rows.append(_row(f"the same across the netns hosts, {r['rate_hz']:g} Hz",
                         f"{_f(p50)}x / {_f(p99)}x", met))
    if not latency.get("netns"):
        rows.append(_row("the same across the netns hosts", latency.get("netns_skipped") or "no netns run", None))
    return rows


def _cpu_rows(latency):
    rows = []
    for r, o in _open_rates(latency):
        chain, shaped = o.get("cpu_ratio_chain") or {}, o.get("cpu_ratio_system_shape") or {}
        values = [chain.get(s) for s in STATIONS]
        met = None if None in values else max(values) <= CPU_RATIO
        rows.append(_row(f"CPU per master sample <= {CPU_RATIO}x the raw process in its role, {r['rate_hz']:g} Hz",
                         "master / mapper / slave " + " / ".join(_f(v) for v in values) +
                         " (system-shaped raw: " + " / ".join(_f(shaped.get(s)) for s in STATIONS) + ")", met))
    return rows


def _loss_rows(latency):
    rows = []
    for r in latency.get("rates", []):
        if r["rate_hz"] != 1000:
            continue
        o = r.get("open") or {}
        lost = [r.get("lost"), o.get("lost")]
        met = None if None in lost else max(lost) == 0
        rows.append(_row("1 kHz for the run's duration with 0 lost, recorder running",
                         f"secured {r.get('lost')} of {r.get('master_samples_in_window')}, open {o.get('lost')} of "
                         f"{o.get('master_samples_in_window')}", met))
    zero = [r["rate_hz"] for r in latency.get("rates", []) if r.get("lost") == 0]
    zero_open = [r["rate_hz"] for r in latency.get("rates", []) if (r.get("open") or {}).get("lost") == 0]
    highest = _row("the highest rate with 0 lost",
                   f"secured: {_f(max(zero), 0) + ' Hz' if zero else 'none of the rates run'}; open: "
                   f"{_f(max(zero_open), 0) + ' Hz' if zero_open else 'none of the rates run'}",
                   None)
    highest["verdict"] = "stated" if latency.get("rates") else "not measured"
    rows.append(highest)
    growth = {(g["rate_hz"], g["slaves"]): g for g in latency.get("growth", [])}
    one, eight = growth.get((1000.0, 1)), growth.get((1000.0, 8))
    if one and eight:
        followed = eight["slaves_reporting"] == 8
        p50_1, p50_8 = one.get("e2e_p50_us_median"), eight.get("e2e_p50_us_median")
        growth_ratio = p50_8 / p50_1 if p50_1 and p50_8 else None
        met = followed and growth_ratio is not None and growth_ratio <= GROWTH_RATIO
        rows.append(_row(f"8 slaves on one master at 1 kHz, p50 growth 1 -> 8 <= {GROWTH_RATIO}x",
                         f"{eight['slaves_reporting']} of 8 reporting, p50 {_f(p50_1, 0)} -> {_f(p50_8, 0)} µs "
                         f"({_f(growth_ratio)}x; {latency.get('growth_deployment') or 'base deployment'})", met))
    else:
        rows.append(_row("8 slaves on one master at 1 kHz", "no growth run at 1 kHz with 1 and 8 slaves", None))
    return rows


def _ik_rows(kinematics):
    by_name = {r["name"]: r for r in kinematics}
    rows = []
    for name in ("titan/ik_cycle_dls", "titan/ik_step_dls"):
        r = by_name.get(name)
        if r is None:
            rows.append(_row(f"{name} <= {IK_STEP_NS:.0f} ns", "not in this run", None))
            continue
        step = by_name.get("titan/ik_step_dls", {})
        speedup = (step.get("kdl_ns") or 0) / r["project_ns"] if r.get("project_ns") else None
        met = r["project_ns"] <= IK_STEP_NS and speedup is not None and speedup >= IK_STEP_SPEEDUP
        rows.append(_row(f"one slave IK step ({name}) <= {IK_STEP_NS:.0f} ns and >= {IK_STEP_SPEEDUP:g}x KDL's step",
                         f"{r['project_ns']:.0f} ns, {_f(speedup, 1)}x", met))
    r = by_name.get("titan/ik_position_lm")
    if r is None:
        rows.append(_row("position solve", "not in this run", None))
    else:
        ok_rate = (r.get("project_success_rate") or 0) >= (r.get("kdl_success_rate") or 0)
        ratio = r.get("kdl_over_project")
        rows.append(_row(f"position solve to 1e-4 m: success >= KDL LMA's, >= {POSITION_SPEEDUP:g}x its speed",
                         f"success {_f(r.get('project_success_rate'), 3)} vs {_f(r.get('kdl_success_rate'), 3)}, "
                         f"{_f(ratio, 1)}x", ok_rate and ratio is not None and ratio >= POSITION_SPEEDUP))
    return rows


def targets(kinematics, latency):
    """Rows {target, measured, verdict} for every target; latency may be None (not run)."""
    rows = _ik_rows(kinematics)
    if latency is None:
        return rows + [_row("end-to-end latency, CPU and loss", "the latency part did not run", None)]
    return _e2e_rows(latency) + _cpu_rows(latency) + _loss_rows(latency) + rows


def markdown(rows):
    lines = ["## Targets (issue 13)", "",
             "Judged from this run's numbers; why a target is missed and what would close it: "
             "docs/benchmarks_latency.md and docs/benchmarks.md.", "",
             "| target | measured | verdict |", "|---|---|---|"]
    lines += [f"| {r['target']} | {r['measured']} | {r['verdict']} |" for r in rows]
    return lines + [""]
