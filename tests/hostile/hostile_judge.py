"""Properties of a recorded run, per unit of time, for the hostile-input tests (test_hostile.py).

Everything here reads the recordings of teleop-launch (docs/recordings.md) by column name and
judges what the slave did, not how the stations decided it: joint velocity over windows of real
time, EE linear speed, orientation change, motion after an instant, non-finite values.
"""
import json
import math
import os
import re

import numpy as np

import launch_harness as lh

WINDOW_S = 0.020  # issue 9: "no joint ever exceeds its velocity limit over any window of 20 ms or more"


def velocity_limits_rad_s(robot_file):
    """velocity_max_deg_s of every joint of a robot file, in order, as rad/s (the same numbers the
    slave's controller reads through the config loader)."""
    with open(robot_file, encoding="utf-8") as f:
        limits = [float(m.group(1)) for m in re.finditer(r"velocity_max_deg_s:\s*([-+0-9.eE]+)", f.read())]
    if not limits:
        raise AssertionError(f"{robot_file}: no velocity_max_deg_s")
    return np.radians(np.array(limits))


def slave_joints(run, allow_nonfinite="exclude"):
    """(t_ns, seq, q (n, joints)) of slave_joint_state.csv in file order; rows with a non-finite
    value left out (allow_nonfinite="exclude"), or kept (True)."""
    table = run.table("slave_joint_state.csv", {"t_ns": lh.INT, "seq": lh.INT}, (r"q\d+", lh.FLOAT), 1,
                      allow_nonfinite=allow_nonfinite)
    names = sorted((c for c in table.header if re.fullmatch(r"q\d+", c)), key=lambda c: int(c[1:]))
    return table["t_ns"], table["seq"], table.stack(names)


def lives(seq, t_ns=None):
    """Index arrays (file order), one per slave process life (a restarted station counts its seq
    from 1), split also where the slave's time stamps go back (its wall clock was stepped)."""
    seq = np.asarray(seq)
    cut = np.diff(seq) <= 0
    if t_ns is not None:
        cut |= np.diff(np.asarray(t_ns, dtype=np.int64)) < 0
    return [idx for idx in np.split(np.arange(len(seq)), np.where(cut)[0] + 1) if len(idx)]


def window_pairs(t_ns, window_s=WINDOW_S):
    """(i, j): for every sample i, the first sample j at least window_s later."""
    t = np.asarray(t_ns, dtype=np.int64)
    j = np.searchsorted(t, t + int(window_s * 1e9), side="left")
    keep = j < len(t)
    return np.nonzero(keep)[0], j[keep]


def max_joint_velocity_ratio(run, limits, window_s=WINDOW_S):
    """Largest |q_j(t2) - q_j(t1)| / (t2 - t1) / limit_j over windows t2 - t1 >= window_s, within
    each slave life, in slave time stamps (t_ns: each sample's publish time, taken after the
    driver step). Returns (ratio, joint index, t_ns at the window start)."""
    t_ns, seq, q = slave_joints(run)
    worst = (0.0, -1, 0)
    for idx in lives(seq, t_ns):
        t, qq = t_ns[idx], q[idx]
        i, j = window_pairs(t, window_s)
        if not len(i):
            continue
        rate = np.abs(qq[j] - qq[i]) / ((t[j] - t[i]) * 1e-9)[:, None] / limits[None, :]
        k = np.unravel_index(np.argmax(rate), rate.shape)
        if rate[k] > worst[0]:
            worst = (float(rate[k]), int(k[1]), int(t[i[k[0]]]))
    return worst


def slave_pose(run):
    """(t_ns, seq, positions (n, 3), quaternions (n, 4) w,x,y,z) of slave_ee.csv, in file (arrival)
    order."""
    ee = run.slave_ee()
    order = np.arange(len(ee))
    return (ee["t_ns"][order], ee["seq"][order], ee.stack(["x", "y", "z"])[order],
            ee.stack(["qw", "qx", "qy", "qz"])[order])


def max_ee_speed(run, window_s=WINDOW_S, since_ns=None, until_ns=None):
    """Largest slave EE displacement / time over windows >= window_s (within each slave life).
    Returns (speed [m/s], t_ns of the window start)."""
    t, seq, p, _ = slave_pose(run)
    worst = (0.0, 0)
    for idx in lives(seq, t):
        tt, pp = t[idx], p[idx]
        i, j = window_pairs(tt, window_s)
        if since_ns is not None:
            keep = tt[i] >= since_ns
            i, j = i[keep], j[keep]
        if until_ns is not None:
            keep = tt[j] <= until_ns
            i, j = i[keep], j[keep]
        if not len(i):
            continue
        speed = np.linalg.norm(pp[j] - pp[i], axis=1) / ((tt[j] - tt[i]) * 1e-9)
        k = int(np.argmax(speed))
        if speed[k] > worst[0]:
            worst = (float(speed[k]), int(tt[i[k]]))
    return worst


def quaternion_angle(a, b):
    """Angle [rad] of the rotation between unit quaternions a and b (rows)."""
    dots = np.abs(np.sum(np.asarray(a) * np.asarray(b), axis=-1))
    return 2.0 * np.arccos(np.clip(dots, 0.0, 1.0))


def motion_after(run, t0_ns, t1_ns=None):
    """(largest EE distance [m] from the pose at t0, largest orientation change [rad], samples)
    over the slave EE samples in [t0, t1] (t1 = end)."""
    t, _, p, qt = slave_pose(run)
    window = (t >= t0_ns) & ((t <= t1_ns) if t1_ns is not None else True)
    if np.sum(window) < 2:
        return 0.0, 0.0, int(np.sum(window))
    pw, qw = p[window], qt[window]
    return (float(np.max(np.linalg.norm(pw - pw[0], axis=1))), float(np.max(quaternion_angle(qw, qw[0]))),
            int(np.sum(window)))


def joint_change_after(run, t0_ns):
    """Largest |q(t) - q(t0)| [rad] over joints and slave samples from t0 on (one life)."""
    t, _, qq = slave_joints(run)
    after = t >= t0_ns
    if np.sum(after) < 2:
        return 0.0, int(np.sum(after))
    return float(np.max(np.abs(qq[after] - qq[after][0]))), int(np.sum(after))


def nonfinite_slave_rows(run):
    """Rows of slave_joint_state.csv holding a non-finite joint value."""
    _, _, q = slave_joints(run, allow_nonfinite=True)
    return int(np.sum(~np.all(np.isfinite(q), axis=1)))


def station_rows(run, station, time_column="t_ns"):
    """[(time, state, received, rejected, message)] of one station's status reports, in time order."""
    status = run.table("status.csv", {"t_ns": lh.INT, "station": lh.STR, "state": lh.STR, "received": lh.INT,
                                      "rejected": lh.INT, "message": lh.STR, "arrival_mono_ns": lh.INT},
                       allow_nonfinite=True)
    rows = [(int(t), st, int(rc), int(rj), m) for t, n, st, rc, rj, m in
            zip(status[time_column], status["station"], status["state"], status["received"], status["rejected"],
                status["message"]) if n == station]
    return sorted(rows, key=lambda r: r[0])


def last_master_sample_ns(run):
    """Time stamp of the last master JointState recorded: after it the scenario is over and the
    slave, by design, times out and holds."""
    return int(np.max(run.table("master_joint_state.csv", {"t_ns": lh.INT})["t_ns"]))


def hostile_events(run, log_name):
    """The JSON lines teleop-hostile printed into the launcher's run_K.log, by event name (a list
    each: an event may repeat, e.g. 'writer')."""
    events = {}
    path = run.path(log_name)
    with open(path, errors="replace") as f:
        for line in f:
            line = line.strip()
            if line.startswith("{"):
                try:
                    record = json.loads(line)
                except json.JSONDecodeError:
                    continue
                events.setdefault(record.get("event"), []).append(record)
    return events


def writer_rows(run, file_name, guids):
    """Rows of a recorded file whose `writer` column is one of the GUIDs (the hostile's samples)."""
    table = run.table(file_name, {"t_ns": lh.INT, "writer": lh.STR}, allow_nonfinite=True)
    return int(np.sum(np.isin(table["writer"], list(guids))))


def read_text(path):
    with open(path, errors="replace") as f:
        return f.read()


def exists(path):
    return os.path.exists(path)


def finite(x):
    return x is not None and math.isfinite(x)


def acceleration_limits_rad_s2(robot_file):
    """acceleration_max_deg_s2 of every joint of a robot file, in order, as rad/s^2."""
    with open(robot_file, encoding="utf-8") as f:
        limits = [float(m.group(1)) for m in re.finditer(r"acceleration_max_deg_s2:\s*([-+0-9.eE]+)", f.read())]
    if not limits:
        raise AssertionError(f"{robot_file}: no acceleration_max_deg_s2")
    return np.radians(np.array(limits))


# Windows over which joint acceleration is judged: the shortest is one 10 ms cycle (an attack
# that reverses every sample shows only there), the longest catches slow ramps.
ACCEL_WINDOWS_S = (0.01, 0.02, 0.05, 0.1)
# A slave JointState is stamped after its cycle's IK and driver step: up to this much off the
# time its set-point was computed for (the 2-core machine under load).
STAMP_ERROR_S = 0.002


def max_joint_acceleration_ratio(run, velocity_limits, acceleration_limits, windows=ACCEL_WINDOWS_S,
                                 since_ns=None, until_ns=None, tolerance=1.05):
    """Largest |q(t) - 2 q(t + W) + q(t + 2W)| / W^2 over every window W of `windows` and t every
    2.5 ms (joints interpolated at the three times, within each slave life, from since_ns to
    until_ns), divided by the bound tolerance x a_max + 4 v e / W^2: what a stamp error e
    (STAMP_ERROR_S) at the window's joint speed v makes of a second difference. Returns (ratio,
    joint index, t_ns, W). A kinematic slave's joint states are its set-points."""
    t_ns, seq, q = slave_joints(run)
    worst = (0.0, -1, 0, 0.0)
    for idx in lives(seq, t_ns):
        t0 = int(t_ns[idx][0])
        t = (t_ns[idx] - t0) * 1e-9
        qq = q[idx]
        for w in windows:
            start = 0.0 if since_ns is None else max(0.0, (since_ns - t0) * 1e-9)
            end = t[-1] - 2 * w if until_ns is None else min(t[-1], (until_ns - t0) * 1e-9) - 2 * w
            if end <= start:
                continue
            s = np.arange(start, end, 0.0025)
            at = [np.array([np.interp(s + k * w, t, qq[:, j]) for j in range(qq.shape[1])]).T for k in range(3)]
            accel = np.abs(at[2] - 2 * at[1] + at[0]) / w ** 2
            speed = np.maximum(np.abs(at[1] - at[0]), np.abs(at[2] - at[1])) / w
            allowed = tolerance * acceleration_limits[None, :] + 4 * speed * STAMP_ERROR_S / w ** 2
            ratio = accel / allowed
            k = np.unravel_index(int(np.argmax(ratio)), ratio.shape)
            if ratio[k] > worst[0]:
                worst = (float(ratio[k]), int(k[1]), t0 + int(s[k[0]] * 1e9), w)
    # Without motion the check would say nothing.
    return worst


def max_ee_travel_excess(run, speed_m_s, allowance_m, since_ns=None, until_ns=None):
    """Largest |p(t2) - p(t1)| - (speed x (t2 - t1) + allowance) over every pair of slave EE samples
    t1 < t2 in [since_ns, until_ns] (one life): > 0 where the EE travelled farther than the speed
    bound and one burst allow. Returns (excess [m], travel [m], window [s]) of the worst pair."""
    t, seq, p, _ = slave_pose(run)
    keep = np.ones(len(t), dtype=bool)
    if since_ns is not None:
        keep &= t >= since_ns
    if until_ns is not None:
        keep &= t <= until_ns
    t, p = t[keep], p[keep]
    worst = (-math.inf, 0.0, 0.0)
    for i in range(len(t) - 1):
        travel = np.linalg.norm(p[i + 1:] - p[i], axis=1)
        window = (t[i + 1:] - t[i]) * 1e-9
        excess = travel - (speed_m_s * window + allowance_m)
        k = int(np.argmax(excess))
        if excess[k] > worst[0]:
            worst = (float(excess[k]), float(travel[k]), float(window[k]))
    return worst
