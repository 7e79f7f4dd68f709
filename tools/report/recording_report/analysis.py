"""Tracking, mapping, constraint and latency figures of merit of one recording (docs/report.md)."""
import numpy as np

from .csv_table import RecordingError
from .percentile import percentile

XYZ = ["x", "y", "z"]
QUAT = ["qw", "qx", "qy", "qz"]


# ----------------------------------------------------------------------------- small helpers
def error_stats(error):
    """Max and RMS of the norms of an (n, 3) error [m], and per axis; None when n = 0."""
    error = np.asarray(error, dtype=float).reshape(-1, 3)
    if len(error) == 0:
        return {"samples": 0, "max_m": None, "rms_m": None,
                "max_abs_axis_m": [None, None, None], "rms_axis_m": [None, None, None]}
    norm = np.linalg.norm(error, axis=1)
    return {
        "samples": int(len(error)),
        "max_m": float(np.max(norm)),
        "rms_m": float(np.sqrt(np.mean(norm ** 2))),
        "max_abs_axis_m": [float(v) for v in np.max(np.abs(error), axis=0)],
        "rms_axis_m": [float(v) for v in np.sqrt(np.mean(error ** 2, axis=0))],
    }


def norm_stats(values):
    """Max and RMS of non-negative scalars; None when empty."""
    values = np.asarray(values, dtype=float)
    if len(values) == 0:
        return None, None
    return float(np.max(values)), float(np.sqrt(np.mean(values ** 2)))


def seq_stats(seq):
    """Counts of one stream's sequence numbers, in the order received: lost = gaps in seq."""
    seq = np.asarray(seq, dtype=np.int64)
    if len(seq) == 0:
        return {"samples": 0, "lost": 0, "duplicates": 0, "out_of_order": 0}
    unique = np.unique(seq)
    return {
        "samples": int(len(seq)),
        "lost": int(unique[-1] - unique[0] + 1 - len(unique)),
        "duplicates": int(len(seq) - len(unique)),
        "out_of_order": int(np.sum(np.diff(seq) < 0)),
    }


def quaternion_angle(q_a, q_b):
    """Rotation angle [rad] between unit quaternions (rows w, x, y, z), sign-insensitive."""
    q_a = q_a / np.linalg.norm(q_a, axis=1, keepdims=True)
    q_b = q_b / np.linalg.norm(q_b, axis=1, keepdims=True)
    dot = np.clip(np.abs(np.sum(q_a * q_b, axis=1)), 0.0, 1.0)
    return 2.0 * np.arccos(dot)


def point_to_polyline_distance(points, polyline, chunk=512):
    """Distance [m] of each point (n, 3) to the polyline through the vertices (m, 3)."""
    points = np.asarray(points, dtype=float).reshape(-1, 3)
    polyline = np.asarray(polyline, dtype=float).reshape(-1, 3)
    if len(polyline) == 0:
        raise ValueError("empty polyline")
    if len(polyline) == 1:
        return np.linalg.norm(points - polyline[0], axis=1)
    start = polyline[:-1]
    edge = polyline[1:] - start
    length2 = np.sum(edge ** 2, axis=1)
    safe = np.where(length2 > 0.0, length2, 1.0)  # a zero-length edge is its start point
    out = np.empty(len(points))
    for i in range(0, len(points), chunk):
        p = points[i:i + chunk, None, :]                       # (c, 1, 3)
        s = np.sum((p - start) * edge, axis=2) / safe          # (c, m-1)
        s = np.clip(np.where(length2 > 0.0, s, 0.0), 0.0, 1.0)
        nearest = start + s[:, :, None] * edge                 # (c, m-1, 3)
        out[i:i + chunk] = np.min(np.linalg.norm(p - nearest, axis=2), axis=1)
    return out


def time_sorted(table, key="t_ns"):
    """Row order by time (ties by seq when present); a permutation index."""
    if "seq" in table:
        return np.lexsort((table["seq"], table[key]))
    return np.argsort(table[key], kind="stable")


class MasterPath:
    """Master EE position [m] (WAM base) as a function of the master sample time [ns]."""

    def __init__(self, master_ee):
        order = time_sorted(master_ee)
        t_ns = master_ee["t_ns"][order]
        positions = master_ee.stack(XYZ)[order]
        self.t_ns, first = np.unique(t_ns, return_index=True)
        self.positions = positions[first]

    def covers(self, t_ns):
        t_ns = np.asarray(t_ns, dtype=np.int64)
        if len(self.t_ns) == 0:
            return np.zeros(t_ns.shape, dtype=bool)
        return (t_ns >= self.t_ns[0]) & (t_ns <= self.t_ns[-1])

    def at(self, t_ns):
        """Positions at times inside the recorded span, linear between samples."""
        t_ns = np.asarray(t_ns, dtype=np.int64)
        # Relative times keep the interpolation exact at ns resolution in float64.
        base = self.t_ns[0]
        x = (t_ns - base).astype(float)
        xp = (self.t_ns - base).astype(float)
        return np.column_stack([np.interp(x, xp, self.positions[:, i]) for i in range(3)])


# ----------------------------------------------------------------------------- the analysis
class Analysis:
    """Everything the summary and the figures need; `summary` holds the stable JSON keys."""

    def __init__(self, recording):
        self.recording = recording
        self.run = recording.run
        self.warnings = list(recording.warnings)
        self.series = {}
        self.summary = {}
        self._analyse()

    # --- pieces
    def _time_origin(self):
        candidates = []
        for name in ("master_joint_state.csv", "master_ee.csv", "master_desired.csv"):
            table = self.recording.table(name)
            if table is not None and len(table):
                candidates.append(int(np.min(table["t_ns"])))
        if not candidates:
            for table in self.recording.tables.values():
                if table is not None and len(table) and "t_ns" in table:
                    candidates.append(int(np.min(table["t_ns"])))
        return min(candidates) if candidates else 0

    def seconds(self, t_ns):
        return (np.asarray(t_ns, dtype=np.int64) - self.t0_ns).astype(float) * 1e-9

    def _master_tracking(self):
        desired = self.recording.table("master_desired.csv")
        if desired is None:
            self.warnings.append("master_desired.csv absent (not a sim-driver run): no master "
                                 "tracking error")
            return dict(error_stats(np.zeros((0, 3))), available=False)
        order = time_sorted(desired)
        d = desired.stack(["desired_" + a for a in XYZ])[order]
        a = desired.stack(["actual_" + a for a in XYZ])[order]
        t = desired["t_ns"][order]
        self.series["master_desired"] = {"t_s": self.seconds(t), "desired": d, "actual": a,
                                         "error": a - d}
        return dict(error_stats(a - d), available=len(desired) > 0)

    def _command_index(self):
        commands = self.recording.table("cartesian_command.csv")
        order = time_sorted(commands)
        self.commands_sorted = order
        index = {}
        for row in order:  # later commands win when a source time repeats
            index[int(commands["source_t_ns"][row])] = row
        return index

    def _slave_tracking(self):
        slave = self.recording.table("slave_ee.csv")
        commands = self.recording.table("cartesian_command.csv")
        index = self._command_index()
        order = time_sorted(slave)
        rows = [r for r in order if int(slave["source_t_ns"][r]) in index]
        unmatched = len(order) - len(rows)
        matched_cmd = np.array([index[int(slave["source_t_ns"][r])] for r in rows], dtype=int)
        rows = np.array(rows, dtype=int)
        actual = slave.stack(XYZ)[rows] if len(rows) else np.zeros((0, 3))
        target = commands.stack(XYZ)[matched_cmd] if len(rows) else np.zeros((0, 3))
        error = actual - target
        # source_t_ns = 0: the slave has not followed any command yet (start-up, before the engage).
        not_yet = int(np.sum(slave["source_t_ns"] == 0))
        stats = dict(error_stats(error), available=len(rows) > 0, unmatched_samples=int(unmatched),
                     before_first_command_samples=not_yet)
        if len(rows):
            angle = quaternion_angle(slave.stack(QUAT)[rows], commands.stack(QUAT)[matched_cmd])
            stats["orientation_max_rad"], stats["orientation_rms_rad"] = norm_stats(angle)
        else:
            stats["orientation_max_rad"] = stats["orientation_rms_rad"] = None
        if unmatched > not_yet:
            self.warnings.append(f"{unmatched - not_yet} of {len(order)} slave samples follow a "
                                 f"command the recording does not hold (lost by the recorder)")
        self.series["slave"] = {
            "t_s": self.seconds(slave["t_ns"][order]), "actual_all": slave.stack(XYZ)[order],
            "matched_t_s": self.seconds(slave["t_ns"][rows]) if len(rows) else np.zeros(0),
            "actual": actual, "target": target, "error": error}
        cmd_order = self.commands_sorted
        self.series["commands"] = {"t_s": self.seconds(commands["t_ns"][cmd_order]),
                                   "target": commands.stack(XYZ)[cmd_order],
                                   "engaged": commands["engaged"][cmd_order]}
        return stats

    def _segments(self):
        """Contiguous runs of engaged commands (publish order): [(first row, last row)]."""
        commands = self.recording.table("cartesian_command.csv")
        engaged = commands["engaged"][self.commands_sorted]
        segments = []
        start = None
        for i, flag in enumerate(engaged):
            if flag and start is None:
                start = i
            if not flag and start is not None:
                segments.append((start, i - 1))
                start = None
        if start is not None:
            segments.append((start, len(engaged) - 1))
        return [(self.commands_sorted[a], self.commands_sorted[b]) for a, b in segments]

    def _anchor_pieces(self, segments):
        """Segments split where the engaged commands stop for longer than the mapper's master
        timeout: the mapper re-anchors there (continuing from its last target), so the master
        motion during the gap is, by design, not carried to the slave."""
        commands = self.recording.table("cartesian_command.csv")
        limit_ns = int(self.run.master_timeout_s * 1e9)
        position = {row: i for i, row in enumerate(self.commands_sorted)}
        pieces = []
        for first, last in segments:
            rows = self.commands_sorted[position[first]:position[last] + 1]
            t_ns = commands["t_ns"][rows]
            cuts = np.nonzero(np.diff(t_ns) > limit_ns)[0]
            starts = np.concatenate([[0], cuts + 1])
            ends = np.concatenate([cuts, [len(rows) - 1]])
            pieces += [(rows[a], rows[b], a > 0) for a, b in zip(starts, ends)]
        return pieces

    def _mapping_path(self, segments):
        """Per engaged segment: slave EE displacement vs C * S_R_M * master EE displacement."""
        pieces = self._anchor_pieces(segments)
        splits = len(pieces) - len(segments)
        if splits:
            self.warnings.append(f"{splits} gap(s) in the engaged commands "
                                 f"longer than the mapper's master timeout "
                                 f"({self.run.master_timeout_s:g} s): the mapper re-anchors there; "
                                 f"the mapping check restarts at each")
        segments = pieces
        commands = self.recording.table("cartesian_command.csv")
        slave = self.recording.table("slave_ee.csv")
        master = MasterPath(self.recording.table("master_ee.csv"))
        c_t = self.run.scale_translation
        s_r_m = self.run.slave_base_R_master_base
        errors, lag_free, evaluated = [], [], 0
        plot = []
        slave_order = time_sorted(slave)
        slave_source = slave["source_t_ns"][slave_order]
        slave_pos = slave.stack(XYZ)[slave_order]
        slave_t = slave["t_ns"][slave_order]
        for first, last, after_gap in segments:
            s0 = int(commands["source_t_ns"][first])
            s1 = int(commands["source_t_ns"][last])
            inside = (slave_source >= s0) & (slave_source <= s1) & master.covers(slave_source)
            if not np.any(inside) or not master.covers([s0])[0]:
                continue
            evaluated += 1
            src = slave_source[inside]
            pos = slave_pos[inside]
            # Segment start: the slave EE last recorded before the engaging command was published
            # (the slave holds still there), against the master EE at that command's source time.
            # Independent of which of the first commands the slave happened to receive.
            # After a stream gap the mapper continues from its last target, where the slave (still
            # moving) is not yet: that target, the piece's first, is the start there.
            before = np.nonzero(slave_t <= commands["t_ns"][first])[0]
            if after_gap:
                ref_slave = commands.stack(XYZ)[first]
            else:
                ref_slave = slave_pos[before[-1]] if len(before) else pos[0]
            ref_source = s0
            ref_master = master.at([s0])[0]
            mapped = ref_slave + c_t * (master.at(src) - ref_master) @ s_r_m.T
            errors.append(np.linalg.norm(pos - mapped, axis=1))
            # The mapped master path over the segment, as a polyline (lag-free check).
            in_span = (master.t_ns >= ref_source) & (master.t_ns <= min(s1, master.t_ns[-1]))
            times = np.unique(np.concatenate([[ref_source], master.t_ns[in_span],
                                              [min(s1, int(master.t_ns[-1]))]]))
            polyline = ref_slave + c_t * (master.at(times) - ref_master) @ s_r_m.T
            lag_free.append(point_to_polyline_distance(pos, polyline))
            plot.append({"t_s": self.seconds(slave_t[inside]), "error": errors[-1],
                         "lag_free": lag_free[-1], "mapped_path": polyline, "slave": pos})
        self.series["mapping"] = plot
        err = np.concatenate(errors) if errors else np.zeros(0)
        free = np.concatenate(lag_free) if lag_free else np.zeros(0)
        max_m, rms_m = norm_stats(err)
        free_max, free_rms = norm_stats(free)
        return {"available": len(err) > 0, "segments_evaluated": evaluated,
                "stream_gap_splits": splits,
                "samples": int(len(err)), "max_m": max_m, "rms_m": rms_m,
                "lag_free_max_m": free_max, "lag_free_rms_m": free_rms,
                "scale_translation": c_t,
                "slave_base_R_master_base": [[float(v) for v in row] for row in s_r_m]}

    def _constraint_series(self):
        """{name: (t_ns, values, source file)} of each constraint quantity that can be had."""
        out = {}
        desired = self.recording.table("master_desired.csv")
        if desired is not None and len(desired):
            order = time_sorted(desired)
            t = desired["t_ns"][order]
            out["joint_volume"] = (t, desired["joint_four_distance_m"][order], "master_desired.csv")
            out["obstacle"] = (t, desired["obstacle_distance_m"][order], "master_desired.csv")
            out["joint_limit"] = (t, desired["constrained_joint_rad"][order], "master_desired.csv")
            return out
        master_ee = self.recording.table("master_ee.csv")
        if len(master_ee):
            order = time_sorted(master_ee)
            joint4 = master_ee.stack(["joint4_x", "joint4_y", "joint4_z"])[order]
            # ASSUMPTION: the JVLC centre is joint four at reset, taken as the first recorded sample.
            out["joint_volume"] = (master_ee["t_ns"][order],
                                   np.linalg.norm(joint4 - joint4[0], axis=1), "master_ee.csv")
        joints = self.recording.table("master_joint_state.csv")
        column = f"q{self.run.joint_limit_index + 1}"
        if len(joints) and column in joints:
            order = time_sorted(joints)
            out["joint_limit"] = (joints["t_ns"][order], joints[column][order],
                                  "master_joint_state.csv")
        return out

    def _active_constraint(self):
        from .recording import CONSTRAINT_NAMES
        if self.run.constraint is not None:
            return self.run.constraint, "run.json"
        desired = self.recording.table("master_desired.csv")
        if desired is not None and len(desired):
            names = [CONSTRAINT_NAMES.get(str(v).strip().lower(), str(v).strip().lower())
                     for v in desired["active_constraint"]]
            names = [n for n in names if n != "none"]
            if names:
                values, counts = np.unique(names, return_counts=True)
                return str(values[np.argmax(counts)]), "master_desired.csv"
        return "none", "default"

    def _constraints(self):
        run = self.run
        bounds = {
            "joint_volume": (run.joint_volume_radius_m, "upper", "m",
                             "joint four distance from the JVLC centre"),
            "obstacle": (run.obstacle_radius_m, "lower", "m",
                         "obstacle point distance from the obstacle centre"),
            "joint_limit": (run.joint_limit_rad, run.joint_limit_side, "rad",
                            f"constrained joint q{run.joint_limit_index + 1}"),
        }
        active, active_source = self._active_constraint()
        series = self._constraint_series()
        self.series["constraints"] = {}
        result = {"active": active, "active_from": active_source}
        for name, (threshold, side, unit, label) in bounds.items():
            entry = {"available": name in series, "source": None, "label": label,
                     "threshold": float(threshold), "bound": side, "unit": unit,
                     "samples": 0, "min_value": None, "max_value": None, "initially_satisfied": None,
                     "exceeded": None, "exceeded_by": None, "exceeded_after_feasible_by": None}
            if name in series:
                t, values, source = series[name]
                values = np.asarray(values, dtype=float)
                violation = values - threshold if side == "upper" else threshold - values
                feasible = np.nonzero(violation <= 0.0)[0]
                entry.update({
                    "source": source, "samples": int(len(values)),
                    "min_value": float(np.min(values)), "max_value": float(np.max(values)),
                    "initially_satisfied": bool(violation[0] <= 0.0),
                    "exceeded": bool(np.max(violation) > 0.0),
                    "exceeded_by": float(max(0.0, np.max(violation))),
                    "exceeded_after_feasible_by":
                        float(max(0.0, np.max(violation[feasible[0]:]))) if len(feasible) else None,
                })
                self.series["constraints"][name] = {"t_s": self.seconds(t), "values": values,
                                                    "threshold": threshold, "unit": unit,
                                                    "label": label, "source": source}
            result[name] = entry
        return result

    def _latency(self):
        latency = self.recording.table("latency.csv")
        e2e_ms = latency["e2e_ns"].astype(float) * 1e-6 if len(latency) else np.zeros(0)
        self.series["latency_ms"] = e2e_ms
        if len(e2e_ms) == 0:
            return {"available": False, "samples": 0, "p50_ms": None, "p90_ms": None,
                    "p99_ms": None, "max_ms": None, "min_ms": None, "mean_ms": None}
        if np.any(e2e_ms < 0):
            self.warnings.append("latency.csv: negative e2e_ns (clocks of the hosts disagree)")
        return {"available": True, "samples": int(len(e2e_ms)),
                "p50_ms": percentile(e2e_ms, 0.50),
                "p90_ms": percentile(e2e_ms, 0.90),
                "p99_ms": percentile(e2e_ms, 0.99),
                "max_ms": float(np.max(e2e_ms)), "min_ms": float(np.min(e2e_ms)),
                "mean_ms": float(np.mean(e2e_ms))}

    def _security(self):
        """Which stations reported running without DDS Security (status.csv's `secured` column,
        0 or 1; a recording made before the column says nothing: known False)."""
        status = self.recording.table("status.csv")
        if status is None or "secured" not in status.header:
            return {"known": False, "unsecured_stations": []}
        unsecured = sorted({str(n) for n, s in zip(status["station"], status["secured"]) if str(s).strip() == "0"})
        return {"known": True, "unsecured_stations": unsecured}

    def _counts(self, segments):
        rec = self.recording
        commands = rec.table("cartesian_command.csv")
        status = rec.table("status.csv")
        master = seq_stats(rec.table("master_joint_state.csv")["seq"])
        slave = seq_stats(rec.table("slave_joint_state.csv")["seq"])
        cmd = seq_stats(commands["seq"])
        desired = rec.table("master_desired.csv")
        return {
            "master_samples": master["samples"], "master_lost": master["lost"],
            "master_duplicates": master["duplicates"], "master_out_of_order": master["out_of_order"],
            "master_ee_samples": len(rec.table("master_ee.csv")),
            "master_desired_samples": len(desired) if desired is not None else 0,
            "slave_samples": slave["samples"], "slave_lost": slave["lost"],
            "slave_duplicates": slave["duplicates"], "slave_out_of_order": slave["out_of_order"],
            "slave_ee_samples": len(rec.table("slave_ee.csv")),
            "commands": cmd["samples"], "commands_lost": cmd["lost"],
            "commands_duplicates": cmd["duplicates"], "commands_out_of_order": cmd["out_of_order"],
            "engaged_commands": int(np.sum(commands["engaged"])),
            "engaged_segments": len(segments),
            "latency_samples": len(rec.table("latency.csv")),
            "status_samples": len(status) if status is not None else 0,
            # Rows left out: non-finite values (samples the stations must reject), by file; last
            # rows cut short by a recorder killed mid-write.
            "nonfinite_rows_excluded": rec.excluded_rows(),
            "partial_rows_dropped": rec.partial_rows(),
        }

    def _analyse(self):
        run = self.run
        self.t0_ns = self._time_origin()
        master_tracking = self._master_tracking()
        slave_tracking = self._slave_tracking()
        segments = self._segments()
        mapping = self._mapping_path(segments)
        constraints = self._constraints()
        latency = self._latency()
        counts = self._counts(segments)
        security = self._security()
        if security["unsecured_stations"]:
            self.warnings.append("UNSECURED: " + ", ".join(security["unsecured_stations"])
                                 + " ran without DDS Security (an open deployment)")
        if run.defaults_used:
            self.warnings.append("run.json does not give: " + ", ".join(run.defaults_used)
                                 + "; defaults used")
        self.summary = {
            "report_version": 1,
            "recording": self.recording.folder,
            "scenario": {"name": run.scenario_name, "seed_reference": run.seed_reference,
                         "file": run.scenario_file, "constraint": constraints["active"]},
            "time_origin_ns": int(self.t0_ns),
            "duration_s": None,
            "engage_ns": run.engage_ns,
            "end_ns": run.end_ns,
            "exit_codes": run.exit_codes,
            "master_tracking": master_tracking,
            "slave_tracking": slave_tracking,
            "mapping_path": mapping,
            "constraints": constraints,
            "latency": latency,
            "counts": counts,
            "security": security,
            "engaged_segments": counts["engaged_segments"],
            "figures": [],
            "warnings": self.warnings,
        }
        last = [int(np.max(t["t_ns"])) for t in self.recording.tables.values()
                if t is not None and len(t) and "t_ns" in t]
        if last:
            self.summary["duration_s"] = float((max(last) - self.t0_ns) * 1e-9)


def analyse(recording):
    try:
        return Analysis(recording)
    except (KeyError, IndexError) as err:  # a column the schema did not guarantee
        raise RecordingError(f"{recording.folder}: inconsistent recording: {err}") from err
