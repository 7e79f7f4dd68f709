"""Loading a run folder written by teleop-launch (docs/recordings.md) into tables and run facts."""
import json
import math
import os

import numpy as np

from .parameters import declaration, default_number
from .csv_table import (BOOL, FLOAT, INT, NONFINITE_ALLOW, NONFINITE_EXCLUDE, STR, RecordingError,
                        read_table)

# Thresholds of chapter 6 when run.json does not carry the constraint parameters: the declared
# defaults of a constraints file (config/parameters.json; the seed's values).
DEFAULT_JOINT_VOLUME_RADIUS_M = default_number("constraints", "joint_volume", "radius")  # 6 in (6.1.3)
DEFAULT_OBSTACLE_RADIUS_M = default_number("constraints", "obstacle", "radius")  # 8 in (6.1.2)
DEFAULT_JOINT_LIMIT_RAD = math.radians(default_number("constraints", "joint_limit", "limit_deg"))  # 6.1.1
DEFAULT_JOINT_LIMIT_INDEX = int(default_number("constraints", "joint_limit", "joint_index"))  # 0-based: q2
DEFAULT_JOINT_LIMIT_SIDE = declaration("constraints", "joint_limit", "side")["default"]
DEFAULT_MASTER_TIMEOUT_S = default_number("deployment", "mapper", "master_timeout_s")

CONSTRAINT_NAMES = {  # run.json / scenario spellings -> the report's names
    "none": "none", "": "none",
    "jvlc": "joint_volume", "joint_volume": "joint_volume",
    "obstacle": "obstacle",
    "joint_limit": "joint_limit", "jla": "joint_limit",
}

POSE = {"x": FLOAT, "y": FLOAT, "z": FLOAT, "qw": FLOAT, "qx": FLOAT, "qy": FLOAT, "qz": FLOAT}

# Sample files record what crossed DDS, a foreign or faulty writer's samples too: a row with a NaN
# or an infinity is a sample the stations must have rejected. The report counts such rows and
# leaves them out of every statistic (NONFINITE_EXCLUDE) instead of refusing the recording.
X = NONFINITE_EXCLUDE
FILES = {
    # name: (schema, extra pattern, minimum extra columns, required, non-finite mode, empty ok)
    "master_joint_state.csv": ({"t_ns": INT, "seq": INT}, (r"q\d+", FLOAT), 1, True, X, False),
    "slave_joint_state.csv": ({"t_ns": INT, "seq": INT}, (r"q\d+", FLOAT), 1, True, X, False),
    "master_ee.csv": ({"t_ns": INT, "seq": INT, "x": FLOAT, "y": FLOAT, "z": FLOAT,
                       "joint4_x": FLOAT, "joint4_y": FLOAT, "joint4_z": FLOAT},
                      None, 0, True, X, False),
    "slave_ee.csv": (dict({"t_ns": INT, "seq": INT, "source_t_ns": INT}, **POSE),
                     None, 0, True, X, False),
    "cartesian_command.csv": (dict({"t_ns": INT, "seq": INT, "source_t_ns": INT}, **POSE,
                                   vx=FLOAT, vy=FLOAT, vz=FLOAT, wx=FLOAT, wy=FLOAT, wz=FLOAT,
                                   engaged=BOOL),
                              None, 0, True, X, False),
    "latency.csv": ({"t_ns": INT, "seq": INT, "source_t_ns": INT, "e2e_ns": INT},
                    None, 0, True, X, False),
    "master_desired.csv": ({"t_ns": INT, "desired_x": FLOAT, "desired_y": FLOAT,
                            "desired_z": FLOAT, "actual_x": FLOAT, "actual_y": FLOAT,
                            "actual_z": FLOAT, "active_constraint": STR,
                            "constrained_joint_rad": FLOAT, "obstacle_distance_m": FLOAT,
                            "joint_four_distance_m": FLOAT},
                           None, 0, False, X, False),
    # Status samples carry NaN residuals when a station has not solved yet: allowed here.
    "status.csv": ({"t_ns": INT, "station": STR, "state": STR}, None, 0, False, NONFINITE_ALLOW,
                   True),
}


class RunInfo:
    """The facts of run.json the report uses, with the defaults it fell back to."""

    def __init__(self):
        self.scenario_name = "unnamed run"
        self.seed_reference = ""
        self.scenario_file = ""
        self.constraint = None          # report name, or None when run.json does not say
        self.scale_translation = default_number("deployment", "mapper", "scale_translation")
        self.scale_rotation = default_number("deployment", "mapper", "scale_rotation")
        self.slave_base_R_master_base = np.eye(3)
        self.engage_ns = None
        self.end_ns = None
        self.events = []                # [(t_ns, label)]
        self.exit_codes = {}
        self.master_timeout_s = DEFAULT_MASTER_TIMEOUT_S
        self.joint_volume_radius_m = DEFAULT_JOINT_VOLUME_RADIUS_M
        self.obstacle_radius_m = DEFAULT_OBSTACLE_RADIUS_M
        self.joint_limit_rad = DEFAULT_JOINT_LIMIT_RAD
        self.joint_limit_index = DEFAULT_JOINT_LIMIT_INDEX
        self.joint_limit_side = DEFAULT_JOINT_LIMIT_SIDE
        self.defaults_used = []         # names of facts run.json did not give
        self.raw = {}

    def title(self):
        return f"{self.scenario_name} ({self.seed_reference})" if self.seed_reference \
            else self.scenario_name


class Recording:
    """All tables of one run folder; optional files absent are None."""

    def __init__(self, folder, run, tables):
        self.folder = folder
        self.run = run
        self.tables = tables
        # Facts about the recording itself (rows cut short, rejected samples, an unfinished run).
        self.warnings = [w for t in tables.values() if t is not None for w in t.warnings]
        if run.raw.get("result") == "running":
            self.warnings.append("run.json says result 'running': the launcher did not finish the run "
                                 "(killed?); the recording ends where it was last flushed")

    def excluded_rows(self):
        """{file name: rows left out for non-finite values} of the files that have any."""
        return {os.path.basename(t.path): len(t.excluded_lines) for t in self.tables.values()
                if t is not None and t.excluded_lines}

    def partial_rows(self):
        """Names of the files whose last row was cut short and left out."""
        return sorted(os.path.basename(t.path) for t in self.tables.values()
                      if t is not None and t.partial_line is not None)

    def table(self, name):
        return self.tables.get(name)


def _lookup(data, *paths):
    """The first of the dotted key paths present in nested dicts, or None."""
    for path in paths:
        node = data
        for key in path.split("."):
            if isinstance(node, dict) and key in node:
                node = node[key]
            else:
                node = None
                break
        if node is not None:
            return node
    return None


def _number(path, key, value):
    if isinstance(value, bool) or not isinstance(value, (int, float)) or not math.isfinite(value):
        raise RecordingError(f"{path}: key '{key}': expected a finite number, got {value!r}")
    return float(value)


def _rotation(path, value):
    try:
        matrix = np.array(value, dtype=float)
    except (TypeError, ValueError):
        matrix = None
    if matrix is not None and matrix.shape == (9,):
        matrix = matrix.reshape(3, 3)  # row-major
    if matrix is None or matrix.shape != (3, 3) or not np.all(np.isfinite(matrix)):
        raise RecordingError(f"{path}: key 'slave_base_R_master_base': expected 3 rows of 3 "
                             f"numbers, got {value!r}")
    if np.max(np.abs(matrix.T @ matrix - np.eye(3))) > 1e-4 or abs(np.linalg.det(matrix) - 1) > 1e-4:
        raise RecordingError(f"{path}: key 'slave_base_R_master_base': not a rotation matrix")
    return matrix


def parse_run_json(path):
    """Reads run.json (docs/report.md lists the keys read and the spellings accepted)."""
    if not os.path.isfile(path):
        raise RecordingError(f"{path}: file not found")
    try:
        with open(path, encoding="utf-8") as stream:
            data = json.load(stream)
    except json.JSONDecodeError as err:
        raise RecordingError(f"{path}: line {err.lineno}, column {err.colno}: malformed JSON: "
                             f"{err.msg}") from None
    except (OSError, UnicodeDecodeError) as err:
        raise RecordingError(f"{path}: cannot read: {err}") from err
    if not isinstance(data, dict):
        raise RecordingError(f"{path}: line 1: expected a JSON object at the top level")

    run = RunInfo()
    run.raw = data
    scenario = data.get("scenario")
    name = scenario if isinstance(scenario, str) else _lookup(data, "scenario.name", "scenario_name")
    if name is not None:
        run.scenario_name = str(name)
    else:
        run.defaults_used.append("scenario name")
    run.seed_reference = str(_lookup(data, "scenario.seed_reference", "seed_reference") or "")
    run.scenario_file = str(_lookup(data, "scenario_file", "scenario.file") or "")
    constraint = _lookup(data, "scenario.constraint", "constraint")
    if constraint is not None:
        key = str(constraint).strip().lower()
        if key not in CONSTRAINT_NAMES:
            raise RecordingError(f"{path}: key 'constraint': unknown constraint '{constraint}' "
                                 f"(none, joint_limit, obstacle, jvlc)")
        run.constraint = CONSTRAINT_NAMES[key]

    scale = _lookup(data, "scale", "mapping.scale")
    if isinstance(scale, dict):
        translation = _lookup(scale, "translation", "scale_translation")
        rotation = _lookup(scale, "rotation", "scale_rotation")
    elif isinstance(scale, list) and len(scale) == 2:
        translation, rotation = scale
    elif scale is not None and not isinstance(scale, (list, dict)):
        translation, rotation = scale, scale
    else:
        translation = _lookup(data, "scale_translation", "mapping.scale_translation")
        rotation = _lookup(data, "scale_rotation", "mapping.scale_rotation")
    if translation is None:
        run.defaults_used.append("scale translation (1)")
    else:
        run.scale_translation = _number(path, "scale translation", translation)
        if run.scale_translation <= 0:
            raise RecordingError(f"{path}: key 'scale translation': must be > 0")
    if rotation is not None:
        run.scale_rotation = _number(path, "scale rotation", rotation)
    rotation_matrix = _lookup(data, "slave_base_R_master_base", "mapping.slave_base_R_master_base")
    if rotation_matrix is None:
        run.defaults_used.append("slave_base_R_master_base (identity)")
    else:
        run.slave_base_R_master_base = _rotation(path, rotation_matrix)

    for key in ("engage_ns", "end_ns"):
        value = data.get(key)
        if value is not None:
            if isinstance(value, bool) or not isinstance(value, int):
                raise RecordingError(f"{path}: key '{key}': expected an integer [ns], got {value!r}")
            if value > 0:  # teleop-launch writes 0 when the run never engaged
                setattr(run, key, value)
    events = data.get("events") or []
    if isinstance(events, list):
        for event in events:
            if isinstance(event, dict):
                t_ns = _lookup(event, "wall_ns", "t_ns", "time_ns")
                label = _lookup(event, "kind", "event", "type", "name") or "event"
                if isinstance(t_ns, int) and not isinstance(t_ns, bool):
                    target = _lookup(event, "station", "target")
                    run.events.append((t_ns, f"{label} {target}" if target else str(label)))
    codes = _lookup(data, "exit_codes", "stations_exit_codes")
    if isinstance(codes, dict):
        run.exit_codes = dict(codes)

    timeout = _lookup(data, "master_timeout_s", "mapper.master_timeout_s")
    if timeout is not None:
        run.master_timeout_s = _number(path, "master_timeout_s", timeout)
    radius = _lookup(data, "constraints.joint_volume.radius", "constraints.jvlc.radius")
    if radius is not None:
        run.joint_volume_radius_m = _number(path, "constraints.joint_volume.radius", radius)
    radius = _lookup(data, "constraints.obstacle.radius")
    if radius is not None:
        run.obstacle_radius_m = _number(path, "constraints.obstacle.radius", radius)
    limit = _lookup(data, "constraints.joint_limit.limit_rad", "constraints.joint_limit.limit")
    if limit is not None:
        run.joint_limit_rad = _number(path, "constraints.joint_limit.limit", limit)
    else:
        limit = _lookup(data, "constraints.joint_limit.limit_deg")
        if limit is not None:
            run.joint_limit_rad = math.radians(_number(path, "constraints.joint_limit.limit_deg", limit))
    index = _lookup(data, "constraints.joint_limit.joint_index")
    if index is not None:
        if isinstance(index, bool) or not isinstance(index, int) or index < 0:
            raise RecordingError(f"{path}: key 'constraints.joint_limit.joint_index': expected an "
                                 f"integer >= 0, got {index!r}")
        run.joint_limit_index = index
    side = _lookup(data, "constraints.joint_limit.side")
    if side is not None:
        if side not in ("lower", "upper"):
            raise RecordingError(f"{path}: key 'constraints.joint_limit.side': expected lower or "
                                 f"upper, got {side!r}")
        run.joint_limit_side = side
    return run


def load_recording(folder, progress=None):
    """Reads run.json and every CSV of docs/recordings.md; optional files may be missing."""
    run = parse_run_json(os.path.join(folder, "run.json"))
    tables = {}
    for name, (schema, extra, min_extra, required, nonfinite, empty_ok) in FILES.items():
        path = os.path.join(folder, name)
        if not os.path.exists(path):
            if required:
                raise RecordingError(f"{path}: file not found (required, see docs/recordings.md)")
            tables[name] = None
            continue
        if progress:
            progress(f"reading {name}")
        tables[name] = read_table(path, schema, extra, min_extra, nonfinite, empty_ok,
                                  partial_last_row_ok=True)
    return Recording(folder, run, tables)
