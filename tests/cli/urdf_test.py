"""teleop-kin urdf: check_urdf (Debian's liburdfdom-tools) accepts the URDF of every robot file,
and the chain composed from the URDF's own joint origins and axes, independently of the
project's kinematics, puts the EE where `teleop-kin fk` does, to 1e-9 m and 1e-9 in rotation,
over random joints within the limits; joint names, limits and velocities are the robot file's.
Usage: urdf_test.py TELEOP_KIN SOURCE_DIR WORK_DIR"""
import json
import math
import os
import random
import shutil
import subprocess
import sys
import xml.etree.ElementTree as ET

import numpy as np
import yaml

SKIP = 77


def rpy_matrix(roll, pitch, yaw):
    """URDF's rpy: R = Rz(yaw) Ry(pitch) Rx(roll)."""
    cr, sr, cp, sp, cy, sy = math.cos(roll), math.sin(roll), math.cos(pitch), math.sin(pitch), math.cos(yaw), math.sin(yaw)
    rz = np.array([[cy, -sy, 0], [sy, cy, 0], [0, 0, 1]])
    ry = np.array([[cp, 0, sp], [0, 1, 0], [-sp, 0, cp]])
    rx = np.array([[1, 0, 0], [0, cr, -sr], [0, sr, cr]])
    return rz @ ry @ rx


def axis_rotation(axis, angle):
    """Rodrigues: rotation by angle about the unit axis."""
    k = np.asarray(axis, float) / np.linalg.norm(axis)
    kx = np.array([[0, -k[2], k[1]], [k[2], 0, -k[0]], [-k[1], k[0], 0]])
    return np.eye(3) + math.sin(angle) * kx + (1 - math.cos(angle)) * kx @ kx


def homogeneous(rotation, translation):
    t = np.eye(4)
    t[:3, :3] = rotation
    t[:3, 3] = translation
    return t


def compose(urdf_root, q_by_name):
    """base_T_ee from the URDF: walk the joints from the root link to the leaf."""
    joints = {j.find("parent").get("link"): j for j in urdf_root.findall("joint")}
    children = {j.find("child").get("link") for j in urdf_root.findall("joint")}
    link = next(l.get("name") for l in urdf_root.findall("link") if l.get("name") not in children)
    t = np.eye(4)
    while link in joints:
        joint = joints[link]
        o = joint.find("origin")
        xyz = [float(v) for v in o.get("xyz").split()]
        rpy = [float(v) for v in o.get("rpy").split()]
        t = t @ homogeneous(rpy_matrix(*rpy), xyz)
        if joint.get("type") == "revolute":
            axis = [float(v) for v in joint.find("axis").get("xyz").split()]
            t = t @ homogeneous(axis_rotation(axis, q_by_name[joint.get("name")]), [0, 0, 0])
        link = joint.find("child").get("link")
    return t


def main():
    kin, src, work = sys.argv[1:4]
    if not shutil.which("check_urdf"):
        print("SKIP: no check_urdf (Debian package liburdfdom-tools)")
        return SKIP
    os.makedirs(work, exist_ok=True)
    failures = 0
    rng = random.Random(7)
    for robot in ("titan", "wam"):
        robot_file = os.path.join(src, "config", "robots", robot + ".yaml")
        urdf_path = os.path.join(work, robot + ".urdf")
        with open(urdf_path, "w") as f:
            subprocess.run([kin, "urdf", "--robot", robot_file], stdout=f, check=True)
        check = subprocess.run(["check_urdf", urdf_path], capture_output=True, text=True)
        if check.returncode != 0 or "Successfully Parsed XML" not in check.stdout:
            print(f"FAIL: check_urdf {urdf_path}: {check.stdout[-500:]} {check.stderr[-500:]}")
            failures += 1
            continue
        root = ET.parse(urdf_path).getroot()
        with open(robot_file) as f:
            declared = yaml.safe_load(f)["joints"]
        revolute = [j for j in root.findall("joint") if j.get("type") == "revolute"]
        names = [j.get("name") for j in revolute]
        if names != [j["name"] for j in declared]:
            print(f"FAIL: {robot}: URDF joints {names}, robot file {[j['name'] for j in declared]}")
            failures += 1
            continue
        for joint, spec in zip(revolute, declared):
            limit = joint.find("limit")
            for attr, key, scale in (("lower", "position_min_deg", math.pi / 180), ("upper", "position_max_deg", math.pi / 180),
                                     ("velocity", "velocity_max_deg_s", math.pi / 180)):
                if abs(float(limit.get(attr)) - spec[key] * scale) > 1e-12:
                    print(f"FAIL: {robot} {spec['name']} {attr} {limit.get(attr)} != {spec[key]} * pi/180")
                    failures += 1
        worst_p = worst_r = 0.0
        for _ in range(60):
            q = [rng.uniform(math.radians(s["position_min_deg"]), math.radians(s["position_max_deg"])) for s in declared]
            fk = json.loads(subprocess.run([kin, "fk", "--robot", robot_file, "--joints", ",".join(repr(v) for v in q)],
                                           capture_output=True, text=True, check=True).stdout)
            t = compose(root, dict(zip(names, q)))
            worst_p = max(worst_p, float(np.max(np.abs(t[:3, 3] - np.array(fk["position"])))))
            worst_r = max(worst_r, float(np.max(np.abs(t[:3, :3] - np.array(fk["rotation"])))))
        ok = worst_p <= 1e-9 and worst_r <= 1e-9
        print(f"{'ok' if ok else 'FAIL'}: {robot}: check_urdf passes; URDF chain vs teleop-kin fk over 60 random "
              f"joint sets: position {worst_p:.1e} m, rotation {worst_r:.1e}")
        failures += 0 if ok else 1
    return 1 if failures else 0


if __name__ == "__main__":
    sys.exit(main())
