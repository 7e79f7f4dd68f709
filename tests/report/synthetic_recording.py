"""A synthetic run folder in the format of docs/recordings.md whose figures of merit are known.

The model (all numbers below are the test's own, chosen so the expected values have closed forms):
- master EE: rest, a straight line along V1, rest, a clutched-out move along VC, rest, a second
  straight line along V2, rest; 100 Hz.
- mapper: engaged for commands ENGAGE1 and ENGAGE2; target = anchor_s + C * R * (p_m - anchor_m),
  anchors re-taken at each engage (slave anchor = last target), held while disengaged.
- slave: sample j follows the newest engaged command <= j (its source_t_ns), but sits where the
  target was LAG samples earlier, plus a perpendicular bump of BUMP_M for samples in BUMP.
- the slave misses the first command of the second segment (SKIPPED), sent while the master moves.
- recorder: master samples LOST_MASTER and slave joint state LOST_SLAVE missing.
- optionally (Model(stall=(a, b))) the master station publishes nothing for samples a..b-1; the
  mapper then re-anchors at sample b, continuing from its last target (mapper_node.cpp).
"""
import csv
import json
import math
import os

import numpy as np

T0_NS = 1_700_000_000_000_000_000  # wall-clock ns: exact integers needed well above 2^53
DT_NS = 10_000_000
N = 400
P0 = np.array([0.45, 0.10, 0.35])
V1 = np.array([0.0, 0.05, 0.0])       # [m/s], samples 50..199
VC = np.array([0.03, 0.0, 0.0])       # clutched out, samples 230..299
V2 = np.array([-0.03, 0.0, 0.03])     # samples 330..379
ENGAGE1 = (20, 220)                   # engaged commands, inclusive
ENGAGE2 = (290, N - 1)                # engaged while the master still moves along VC
SKIPPED = (290,)                      # engaged commands the slave never follows
C = 0.5
AXIS = np.array([1.0, 2.0, 3.0]) / math.sqrt(14.0)
ANGLE = math.radians(50.0)
P_SA = np.array([1.6, -0.3, 0.9])     # slave EE at rest before the first engage
LAG = 5                               # samples
BUMP = (100, 150)                     # slave samples [start, end) carrying the bump
BUMP_M = 0.002
MASTER_ERR_M = 0.001                  # master actual - desired: (d,0,0) before 200, (0,2d,0) after
SLAVE_ANGLE_RAD = 0.01                # slave orientation offset about z
LOST_MASTER = (120, 121)
LOST_SLAVE = (50,)
SLAVE_DELAY_NS = 2_000_000
JVLC_RADIUS = 0.1524


def rotation(axis, angle):
    k = np.array([[0, -axis[2], axis[1]], [axis[2], 0, -axis[0]], [-axis[1], axis[0], 0]])
    return np.eye(3) + math.sin(angle) * k + (1 - math.cos(angle)) * k @ k


R = rotation(AXIS, ANGLE)


def master_path():
    p = np.zeros((N, 3))
    pos = P0.copy()
    for k in range(N):
        p[k] = pos
        if 50 <= k < 200:
            pos = pos + V1 * DT_NS * 1e-9
        elif 230 <= k < 300:
            pos = pos + VC * DT_NS * 1e-9
        elif 330 <= k < 380:
            pos = pos + V2 * DT_NS * 1e-9
    return p


def engaged(k):
    return ENGAGE1[0] <= k <= ENGAGE1[1] or ENGAGE2[0] <= k <= ENGAGE2[1]


def bump_direction():
    n = np.cross(R @ V1, [0.0, 0.0, 1.0])
    return n / np.linalg.norm(n)


class Model:
    def __init__(self, stall=None):
        self.stall = stall
        self.t_ns = [T0_NS + k * DT_NS for k in range(N)]
        self.p_m = master_path()
        self.published = [stall is None or not stall[0] <= k < stall[1] for k in range(N)]
        self.seq = np.cumsum(self.published) - 1  # per-writer counters stay contiguous in a stall
        self.target = np.zeros((N, 3))
        last = P_SA.copy()
        anchor_m = anchor_s = None
        for k in range(N):
            if engaged(k) and self.published[k]:
                if not engaged(k - 1) or k == 0 or not self.published[k - 1]:
                    anchor_m, anchor_s = self.p_m[k].copy(), last.copy()
                last = anchor_s + C * R @ (self.p_m[k] - anchor_m)
            self.target[k] = last
        self.followed = []  # index of the command slave sample j follows, or None
        newest = None
        for j in range(N):
            if engaged(j) and j not in SKIPPED and self.published[j]:
                newest = j
            self.followed.append(newest)
        n = bump_direction()
        self.offset = np.array([BUMP_M * n if BUMP[0] <= j < BUMP[1] else np.zeros(3)
                                for j in range(N)])
        self.slave = np.array([self.target[max(j - LAG, 0)] + self.offset[j] for j in range(N)])
        e = np.array([[MASTER_ERR_M, 0, 0] if k < 200 else [0, 2 * MASTER_ERR_M, 0]
                      for k in range(N)])
        self.master_actual = self.p_m + e
        k = np.arange(N)
        self.joint_four = np.minimum(0.001 * k, JVLC_RADIUS)
        self.joint_four[250] = 0.1530
        self.obstacle = np.minimum(0.159 + 0.0005 * k, 0.2032)
        self.obstacle[300] = 0.2020
        self.joint = np.maximum(-0.2 - 0.002 * k, math.radians(-30.0))
        self.joint[200] = math.radians(-30.5)
        self.joint4_dir = np.array([0.6, 0.0, 0.8])
        self.joint4_start = np.array([0.0, 0.0, 0.55])
        self.latency_rows = [j for j in range(N) if self.followed[j] == j]
        self.e2e_ns = {j: SLAVE_DELAY_NS + (j % 7) * 100_000 for j in self.latency_rows}


def _write(path, header, rows):
    with open(path, "w", newline="") as stream:
        w = csv.writer(stream)
        w.writerow(header)
        for row in rows:
            w.writerow([repr(v) if isinstance(v, float) else v for v in row])


def write(folder, model=None, with_desired=True, run_overrides=None):
    m = model or Model()
    os.makedirs(folder, exist_ok=True)
    # The layout teleop-launch writes (tools/teleop_launch/main.cpp, writeRunJson).
    run = {
        "scenario": "synthetic_line",
        "scenario_file": "/nowhere/config/scenarios/synthetic_line.yaml",
        "seed_reference": "6.1.3, Fig 6.15-6.19",
        "description": "a straight master line, a lagging slave",
        "constraint": "joint_volume",
        "time_step_s": 0.01,
        "duration_s": N * DT_NS * 1e-9,
        "deployment_file": "/nowhere/config/deployments/local.yaml",
        "master_robot": "/nowhere/config/robots/wam.yaml",
        "slave_robot": "/nowhere/config/robots/titan.yaml",
        "scale_translation": C,
        "scale_rotation": 1.0,
        "slave_base_R_master_base": R.tolist(),
        "domain_id": 42,
        "topic_prefix": "teleop",
        "engage_ns": m.t_ns[ENGAGE1[0]],
        "end_ns": m.t_ns[-1],
        "events": [{"at_s": (ENGAGE1[1] + 1 - ENGAGE1[0]) * DT_NS * 1e-9, "event": "disengage",
                    "wall_ns": m.t_ns[ENGAGE1[1] + 1]},
                   {"at_s": (ENGAGE2[0] - ENGAGE1[0]) * DT_NS * 1e-9, "event": "engage",
                    "wall_ns": m.t_ns[ENGAGE2[0]]}],
        "exit_codes": {"master": 0, "mapper": 0, "slave": 0},
        "samples": {"master": N - len(LOST_MASTER), "slave": N, "commands": N},
        "result": "ok",
    }
    run.update(run_overrides or {})
    with open(os.path.join(folder, "run.json"), "w") as stream:
        json.dump(run, stream, indent=2)
    master_rows = [k for k in range(N) if k not in LOST_MASTER and m.published[k]]
    _write(os.path.join(folder, "master_joint_state.csv"),
           ["t_ns", "seq"] + [f"q{i}" for i in range(1, 8)],
           [[m.t_ns[k], m.seq[k], 0.0, float(m.joint[k]), 0.0, 1.5, 0.0, 0.2, 0.0] for k in master_rows])
    _write(os.path.join(folder, "master_ee.csv"),
           ["t_ns", "seq", "x", "y", "z", "joint4_x", "joint4_y", "joint4_z"],
           [[m.t_ns[k], m.seq[k], *map(float, m.p_m[k]),
             *map(float, m.joint4_start + m.joint_four[k] * m.joint4_dir)] for k in master_rows])
    _write(os.path.join(folder, "slave_joint_state.csv"),
           ["t_ns", "seq"] + [f"q{i}" for i in range(1, 7)],
           [[m.t_ns[j] + SLAVE_DELAY_NS, j, 0.1, 0.2, 0.3, 0.4, 0.5, 0.6]
            for j in range(N) if j not in LOST_SLAVE])
    half = SLAVE_ANGLE_RAD / 2
    _write(os.path.join(folder, "slave_ee.csv"),
           ["t_ns", "seq", "source_t_ns", "x", "y", "z", "qw", "qx", "qy", "qz"],
           [[m.t_ns[j] + SLAVE_DELAY_NS, j,
             m.t_ns[m.followed[j]] if m.followed[j] is not None else 0,
             *map(float, m.slave[j]), math.cos(half), 0.0, 0.0, math.sin(half)] for j in range(N)])
    twist = np.zeros((N, 3))
    twist[1:] = (m.target[1:] - m.target[:-1]) / (DT_NS * 1e-9)
    _write(os.path.join(folder, "cartesian_command.csv"),
           ["t_ns", "seq", "source_t_ns", "x", "y", "z", "qw", "qx", "qy", "qz",
            "vx", "vy", "vz", "wx", "wy", "wz", "engaged"],
           [[m.t_ns[k] + 500_000, m.seq[k], m.t_ns[k], *map(float, m.target[k]), 1.0, 0.0, 0.0,
             0.0, *map(float, twist[k]), 0.0, 0.0, 0.0, int(engaged(k))]
            for k in range(N) if m.published[k]])
    _write(os.path.join(folder, "latency.csv"), ["t_ns", "seq", "source_t_ns", "e2e_ns"],
           [[m.t_ns[j] + m.e2e_ns[j], j, m.t_ns[j], m.e2e_ns[j]] for j in m.latency_rows])
    if with_desired:
        active = ["jvlc" if m.joint_four[k] >= JVLC_RADIUS else "none" for k in range(N)]
        _write(os.path.join(folder, "master_desired.csv"),
               ["t_ns", "desired_x", "desired_y", "desired_z", "actual_x", "actual_y", "actual_z",
                "active_constraint", "constrained_joint_rad", "obstacle_distance_m",
                "joint_four_distance_m"],
               [[m.t_ns[k], *map(float, m.p_m[k]), *map(float, m.master_actual[k]), active[k],
                 float(m.joint[k]), float(m.obstacle[k]), float(m.joint_four[k])]
                for k in range(N) if m.published[k]])
    _write(os.path.join(folder, "status.csv"),
           ["t_ns", "station", "state", "solver_status", "residual", "min_singular_value",
            "tracking_error_m", "received", "rejected", "stale", "hop_latency_last_ns",
            "source_latency_last_ns", "message"],
           [[m.t_ns[0], "slave", "idle", "none", float("nan"), float("nan"), 0.0, 0, 0, 0, 0, 0,
             "waiting, no command yet"],
            [m.t_ns[100], "mapper", "engaged", "converged", 1e-9, 0.3, 0.0, 100, 0, 0, 80000,
             90000, "ok"]])
    for name in ("master.log", "mapper.log", "slave.log"):
        open(os.path.join(folder, name), "w").close()
    return m
