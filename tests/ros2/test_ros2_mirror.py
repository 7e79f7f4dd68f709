#!/usr/bin/python3
"""The ROS 2 mirror as a ROS 2 node would see it, without ROS 2 (docs/ros2.md, issue 24).

The demo runs on the secured local deployment (teleop-launch, domain TELEOP_ITEST_DOMAIN) with
teleop-ros2-mirror beside it (identity ros2_mirror, ROS 2 side on domain TELEOP_ROS2_DOMAIN). A
Cyclone DDS subscriber built from the ROS-2-style IDL (tests/ros2/cyclone_ros2_subscriber.c)
joins the ROS 2 domain after the mirror, as a ROS 2 tool that starts later, and keeps every sample
with its bytes as received. Checked:

- every mirrored topic arrives, under its ROS 2 DDS name and type; robot_description and
  tf_static although the subscriber joined after they were written (transient local);
- a ROS 2 serializer (@foxglove/rosmsg2-serialization, from the ros2/common_interfaces
  definitions) decodes every payload as Cyclone did and encodes it again to the same bytes
  (tools/teleop_mcap/ros2_cdr_check.mjs);
- joint states carry the robot files' joint names and exactly the recorded joints of the sample
  their header.stamp names; EE poses and the target pose are the recorded ones, quaternions in
  ROS order (x, y, z, w); the twist is the command's;
- TF: composing tf_static and tf from each base to its "<robot>_ee" gives the EE pose of the same
  stamp; robot_description is `teleop-kin urdf` of each robot file;
- every station appears in /diagnostics with a level for its state;
- with the mirror on, no sample of the run is lost and the mirror refused none;
- the mirror alone on an open system domain announces readers only: no writer on any topic
  (Cyclone's view of DDS discovery); a deployment that does not enable it is refused.
Skipped (and shown as skipped) without Cyclone DDS or node.
"""
import json
import math
import os
import re
import subprocess
import sys
import tempfile
import time
import unittest

import numpy as np

HERE = os.path.dirname(os.path.realpath(__file__))
sys.path.insert(0, os.path.join(os.path.dirname(HERE), "integration"))

import launch_harness as lh  # noqa: E402

NAMESPACE = "teleop"
TOPICS = {
    f"rt/{NAMESPACE}/master/joint_states": "sensor_msgs/JointState",
    f"rt/{NAMESPACE}/slave/joint_states": "sensor_msgs/JointState",
    f"rt/{NAMESPACE}/master/ee_pose": "geometry_msgs/PoseStamped",
    f"rt/{NAMESPACE}/slave/ee_pose": "geometry_msgs/PoseStamped",
    f"rt/{NAMESPACE}/slave/target_pose": "geometry_msgs/PoseStamped",
    f"rt/{NAMESPACE}/slave/target_twist": "geometry_msgs/TwistStamped",
    "rt/tf": "tf2_msgs/TFMessage",
    "rt/tf_static": "tf2_msgs/TFMessage:latched",
    f"rt/{NAMESPACE}/master/robot_description": "std_msgs/String:latched",
    f"rt/{NAMESPACE}/slave/robot_description": "std_msgs/String:latched",
    "rt/diagnostics": "diagnostic_msgs/DiagnosticArray",
}


def stamp_ns(header):
    return header["stamp"]["sec"] * 1_000_000_000 + header["stamp"]["nanosec"]


def quaternion_matrix(q):
    x, y, z, w = q["x"], q["y"], q["z"], q["w"]
    return np.array([[1 - 2 * (y * y + z * z), 2 * (x * y - z * w), 2 * (x * z + y * w)],
                     [2 * (x * y + z * w), 1 - 2 * (x * x + z * z), 2 * (y * z - x * w)],
                     [2 * (x * z - y * w), 2 * (y * z + x * w), 1 - 2 * (x * x + y * y)]])


def transform_matrix(t):
    m = np.eye(4)
    m[:3, :3] = quaternion_matrix(t["rotation"])
    m[:3, 3] = [t["translation"][k] for k in "xyz"]
    return m


def within(messages, rows, stamp_of=lambda m: stamp_ns(m["header"])):
    """The messages stamped within the recording's span: the mirror runs before the recorder
    starts and after it stops (and through a start teleop-launch repeats)."""
    times = sorted(rows)
    return [m for m in messages if times and times[0] <= stamp_of(m) <= times[-1]]


def robot_joint_names(path):
    import yaml
    with open(path) as f:
        return [str(j["name"]) for j in yaml.safe_load(f)["joints"]]


def wait_for_line(proc_out_path, text, timeout_s):
    deadline = time.monotonic() + timeout_s
    while time.monotonic() < deadline:
        with open(proc_out_path, errors="replace") as f:
            if text in f.read():
                return True
        time.sleep(0.1)
    return False


FORCE_TOPICS = {
    f"rt/{NAMESPACE}/slave/wrench": "geometry_msgs/WrenchStamped",
    f"rt/{NAMESPACE}/master/force": "geometry_msgs/WrenchStamped",
}


class Ros2MirrorOfADemo(unittest.TestCase):
    """The demo on the secured local deployment (no force feedback: no wrench topics)."""
    NAME = "ros2_mirror_demo"
    DEPLOYMENT = None  # local.yaml, the launcher's and the mirror's default
    TOPICS = TOPICS

    @classmethod
    def scenario(cls):
        return "config/scenarios/demo.yaml"

    @classmethod
    def setUpClass(cls):
        cls.subscriber = os.environ.get("TELEOP_CYCLONE_SUBSCRIBER", "")
        cls.check = lh.env_path("TELEOP_CDR_CHECK")
        if not cls.subscriber or not os.path.exists(cls.subscriber):
            raise unittest.SkipTest("no Cyclone DDS subscriber (cyclonedds-dev, cyclonedds-tools: deploy/install_deps.sh)")
        if not os.path.exists(cls.check) or not os.path.exists("/usr/bin/node"):
            raise unittest.SkipTest(f"{cls.check} not built (node/npm missing: deploy/install_deps.sh)")
        cls.bin = lh.env_path("TELEOP_BIN_DIR")
        cls.source = lh.env_path("TELEOP_SOURCE_DIR")
        cls.domain = lh.test_domain_id()
        cls.ros_domain = (int(lh.env_path("TELEOP_ROS2_DOMAIN")) + int(os.environ.get("TELEOP_TEST_DOMAIN_OFFSET", "0"))) % 233
        cls.work = os.path.join(lh.env_path("TELEOP_ITEST_WORK_DIR"), cls.NAME + "_mirror")  # beside the run's folder
        os.makedirs(cls.work, exist_ok=True)
        cls.samples_path = os.path.join(cls.work, "samples.jsonl")
        # A secured start whose mirror never finishes the DDS Security handshake with one station
        # (docs/security.md "Known problems") hears nothing of that station: the whole set-up is
        # started again once, as teleop-launch does for its stations (--start-attempts).
        for cls.attempt in (1, 2):
            cls.set_up_once()
            missing = [t for t in cls.TOPICS if not any(s["topic"] == t for s in cls.samples)]
            # Heard only in a start teleop-launch gave up on (its stations' handshake stalled) is
            # not heard: the new stations' joint states must reach the mirror in the recorded run.
            engage_ns = cls.run_.run_json().get("engage_ns") or 0
            missing += [t for t in (f"rt/{NAMESPACE}/master/joint_states", f"rt/{NAMESPACE}/slave/joint_states")
                        if t in cls.TOPICS and t not in missing
                        and not any(s["topic"] == t and s["value"] is not None
                                    and stamp_ns(s["value"]["header"]) >= engage_ns for s in cls.samples)]
            if not missing or cls.run_.returncode != 0:
                break
            print(f"attempt {cls.attempt}: the mirror heard nothing on {missing}: starting again", file=sys.stderr)

    @classmethod
    def set_up_once(cls):
        if os.path.exists(cls.samples_path):
            os.remove(cls.samples_path)  # an earlier attempt's samples must not pass for this one's
        mirror_out = os.path.join(cls.work, "mirror.out")
        subscriber_out = os.path.join(cls.work, "subscriber.out")
        with open(mirror_out, "w") as out:
            config = ["--config", os.path.join(cls.source, cls.DEPLOYMENT)] if cls.DEPLOYMENT else []
            cls.mirror = subprocess.Popen([os.path.join(cls.bin, "teleop-ros2-mirror"), *config, "--domain-id",
                                           str(cls.domain), "--ros-domain-id", str(cls.ros_domain), "--rate-hz", "30"],
                                          stdout=out, stderr=subprocess.STDOUT)
        try:
            if not wait_for_line(mirror_out, "topics:", 30):
                raise AssertionError("the mirror never started: " + open(mirror_out).read())
            time.sleep(1.0)  # the latched topics are written before the subscriber exists
            with open(subscriber_out, "w") as out:
                cls.cyclone = subprocess.Popen([cls.subscriber, "--domain", str(cls.ros_domain), "--duration", "120",
                                                "--out", cls.samples_path] +
                                               [f"{t}={ty}" for t, ty in cls.TOPICS.items()], stdout=out,
                                               stderr=subprocess.STDOUT)
            cls.run_ = lh.LaunchRun(cls.NAME, cls.scenario(), cls.domain, deployment=cls.DEPLOYMENT).run()
            time.sleep(1.0)  # the last samples cross the mirror
        finally:
            cls.cyclone_rc = lh.stop_child(cls.cyclone, 20.0) if hasattr(cls, "cyclone") else None
            cls.mirror_rc = lh.stop_child(cls.mirror, 20.0)
        with open(mirror_out) as f:
            cls.mirror_text = f.read()
        with open(subscriber_out) as f:
            cls.subscriber_text = f.read()
        cls.samples = []
        with open(cls.samples_path) as f:
            for line in f:
                cls.samples.append(json.loads(line))
        cls.info = cls.run_.run_json()

    def of(self, topic):
        return [s["value"] for s in self.samples if s["topic"] == topic]

    def _csv(self, name):
        import csv
        with open(self.run_.path(name)) as f:
            return list(csv.DictReader(f))

    def robot_path(self, side):
        p = self.info[f"{side}_robot"]
        return p if os.path.isabs(p) else os.path.normpath(os.path.join(self.run_.out_dir, p))

    def test_a_run_with_every_topic_received(self):
        self.assertEqual(self.run_.returncode, 0, self.run_.describe())
        self.assertEqual(self.mirror_rc, 0, self.mirror_text)
        self.assertEqual(self.cyclone_rc, 0, self.subscriber_text)
        for topic, type_name in self.TOPICS.items():
            got = [s for s in self.samples if s["topic"] == topic]
            self.assertTrue(got, f"nothing received on {topic}")
            self.assertEqual({s["type"] for s in got}, {type_name.split(":")[0]}, topic)
            self.assertTrue(all(s["value"] is not None for s in got), f"Cyclone could not decode a sample of {topic}")
        for topic in ("rt/tf_static", f"rt/{NAMESPACE}/master/robot_description",
                      f"rt/{NAMESPACE}/slave/robot_description"):
            self.assertEqual(len(self.of(topic)), 1, f"{topic}: latched, one sample to a late joiner")
        # 30 Hz over a run of about 10 s: the streams are republished all along.
        for topic in (f"rt/{NAMESPACE}/master/joint_states", f"rt/{NAMESPACE}/slave/joint_states",
                      f"rt/{NAMESPACE}/slave/target_pose"):
            self.assertGreater(len(self.of(topic)), 150, topic)

    def test_payloads_decode_and_reencode_byte_for_byte_with_a_ros2_serializer(self):
        done = subprocess.run(["/usr/bin/node", self.check, self.samples_path], capture_output=True, text=True,
                              timeout=300)
        self.assertEqual(done.returncode, 0, done.stdout + done.stderr)
        summary = json.loads(done.stdout)
        self.assertEqual(summary["checked"], len(self.samples))
        self.assertEqual(set(summary["by_topic"]), set(self.TOPICS))
        self.assertEqual(summary["failures"], [])

    def matched_to_recording(self, messages, rows, what):
        """(the messages stamped within the recording, [(message, its recorded row)] of those whose
        stamp is a recorded sample's time): more than 150 within, and 98 % of them recorded (the
        recorder keeps every sample; the mirror republishes the newest: each is one of them)."""
        during = within(messages, rows)
        self.assertGreater(len(during), 150, f"{what} during the recording")
        matched = [(m, rows[stamp_ns(m["header"])]) for m in during if stamp_ns(m["header"]) in rows]
        self.assertGreaterEqual(len(matched), 0.98 * len(during),
                                f"{what}: {len(matched)} of {len(during)} stamps recorded")
        return during, matched

    def check_joint_states(self, side, recording, time_key):
        names = robot_joint_names(self.robot_path(side))
        rows = {int(r[time_key]): r for r in self._csv(recording)}
        for m in self.of(f"rt/{NAMESPACE}/{side}/joint_states"):
            self.assertEqual(m["name"], names)
            self.assertEqual(len(m["position"]), len(names))
            self.assertEqual(m["effort"], [])
        _, matched = self.matched_to_recording(self.of(f"rt/{NAMESPACE}/{side}/joint_states"), rows,
                                               f"{side}: joint states")
        for m, row in matched:
            recorded = [float(row[f"q{j + 1}"]) for j in range(len(names))]
            np.testing.assert_allclose(m["position"], recorded, rtol=1e-9, atol=1e-9)

    def test_joint_states_are_the_recorded_joints_with_the_robot_files_names(self):
        self.check_joint_states("master", "master_joint_state.csv", "t_ns")
        self.check_joint_states("slave", "slave_joint_state.csv", "t_ns")

    def check_poses(self, topic, recording):
        rows = {int(r["t_ns"]): r for r in self._csv(recording)}
        poses, matched = self.matched_to_recording(self.of(topic), rows, topic)
        for m, row in matched:
            p, q = m["pose"]["position"], m["pose"]["orientation"]
            np.testing.assert_allclose([p["x"], p["y"], p["z"]], [float(row[k]) for k in "xyz"], atol=1e-8)
            ros = np.array([q["x"], q["y"], q["z"], q["w"]])
            recorded = np.array([float(row[k]) for k in ("qx", "qy", "qz", "qw")])
            self.assertLess(min(np.abs(ros - recorded).max(), np.abs(ros + recorded).max()), 1e-8,
                            f"{topic}: quaternion (x, y, z, w) {ros} vs recorded {recorded}")
        return poses

    def test_ee_and_target_poses_in_ros_order(self):
        for m in self.check_poses(f"rt/{NAMESPACE}/slave/ee_pose", "slave_ee.csv"):
            self.assertEqual(m["header"]["frame_id"], "titan_base")
        for m in self.check_poses(f"rt/{NAMESPACE}/slave/target_pose", "cartesian_command.csv"):
            self.assertEqual(m["header"]["frame_id"], "titan_base")
        rows = {int(r["t_ns"]): r for r in self._csv("cartesian_command.csv")}
        for m in self.of(f"rt/{NAMESPACE}/slave/target_twist"):
            row = rows.get(stamp_ns(m["header"]))
            if row is not None:
                t = m["twist"]
                got = [t["linear"][k] for k in "xyz"] + [t["angular"][k] for k in "xyz"]
                np.testing.assert_allclose(got, [float(row[k]) for k in ("vx", "vy", "vz", "wx", "wy", "wz")],
                                           atol=1e-9)
        # The master's EE: master_ee.csv has its position.
        rows = {int(r["t_ns"]): r for r in self._csv("master_ee.csv")}
        masters, matched = self.matched_to_recording(self.of(f"rt/{NAMESPACE}/master/ee_pose"), rows,
                                                     "master ee_pose")
        for m, row in matched:
            p = m["pose"]["position"]
            np.testing.assert_allclose([p["x"], p["y"], p["z"]], [float(row[k]) for k in "xyz"], atol=1e-8)
        for m in masters:
            self.assertEqual(m["header"]["frame_id"], "wam_base")

    def test_tf_composes_to_the_ee_pose(self):
        static = {t["child_frame_id"]: (t["header"]["frame_id"], transform_matrix(t["transform"]))
                  for t in self.of("rt/tf_static")[0]["transforms"]}
        self.assertEqual(static["titan_base"][0], "world")
        np.testing.assert_allclose(static["titan_base"][1], np.eye(4), atol=1e-12)
        # The master beside the slave, turned as the index rotation turns its motions (docs/ros2.md).
        self.assertEqual(static["wam_base"][0], "world")
        np.testing.assert_allclose(static["wam_base"][1][:3, :3], np.array(self.info["slave_base_R_master_base"]),
                                   atol=1e-12)
        np.testing.assert_allclose(static["wam_base"][1][:3, 3], self.info["master_base_offset_m"], atol=1e-12)
        for side, robot in (("slave", "titan"), ("master", "wam")):
            ee_by_stamp = {stamp_ns(m["header"]): m["pose"] for m in self.of(f"rt/{NAMESPACE}/{side}/ee_pose")}
            checked = 0
            for tf in self.of("rt/tf"):
                moving = {t["child_frame_id"]: (t["header"]["frame_id"], transform_matrix(t["transform"]))
                          for t in tf["transforms"]}
                if not any(child.startswith(robot + "_") for child in moving):
                    continue
                stamp = stamp_ns(tf["transforms"][0]["header"])
                if stamp not in ee_by_stamp:
                    continue
                tree = {**static, **moving}
                frame, base_T_ee = f"{robot}_ee", np.eye(4)
                while frame != f"{robot}_base":
                    parent, parent_T_frame = tree[frame]
                    base_T_ee = parent_T_frame @ base_T_ee
                    frame = parent
                pose = ee_by_stamp[stamp]
                np.testing.assert_allclose(base_T_ee[:3, 3], [pose["position"][k] for k in "xyz"], atol=1e-9)
                np.testing.assert_allclose(base_T_ee[:3, :3], quaternion_matrix(pose["orientation"]), atol=1e-9)
                checked += 1
            self.assertGreater(checked, 100, f"{side}: TF samples with an EE pose of their stamp")

    def test_robot_description_is_the_urdf_of_each_robot_file(self):
        for side in ("master", "slave"):
            urdf = subprocess.run([os.path.join(self.bin, "teleop-kin"), "urdf", "--robot", self.robot_path(side)],
                                  capture_output=True, text=True, check=True).stdout
            got = self.of(f"rt/{NAMESPACE}/{side}/robot_description")[0]["data"]
            # The comment names the robot file as each was given; the model is the same.
            strip = lambda text: "\n".join(l for l in text.splitlines() if not l.startswith("<!--"))  # noqa: E731
            self.assertEqual(strip(got), strip(urdf), side)

    def test_every_station_in_diagnostics(self):
        statuses = [s for m in self.of("rt/diagnostics") for s in m["status"]]
        names = {s["name"] for s in statuses}
        self.assertTrue({"teleop/master", "teleop/mapper", "teleop/slave"} <= names, names)
        levels = {"idle": 0, "engaged": 0, "starting": 0, "holding": 1, "estopped": 2, "fault": 2}
        for s in statuses:
            state = s["message"].split(":")[0]
            self.assertEqual(s["level"], levels[state], s)
            self.assertEqual({v["key"] for v in s["values"]} >= {"received", "hold_reason", "secured"}, True)
            self.assertEqual({v["key"]: v["value"] for v in s["values"]}["secured"], "1", s)
        self.assertIn("engaged", {s["message"].split(":")[0] for s in statuses if s["name"] == "teleop/slave"})

    def test_nothing_lost_with_the_mirror_on(self):
        counts = self.run_.report()["counts"]
        for key in ("master_lost", "slave_lost", "commands_lost"):
            self.assertEqual(counts[key], 0, key)
        self.assertIn("; 0 refused", self.mirror_text)

    def test_wrench_topics_only_with_force_feedback(self):
        """Without force feedback the mirror writes no wrench topic; with it (the contact run) each
        WrenchStamped is the recorded wrench of its measurement time, in its arm's base."""
        heard = {s["topic"] for s in self.samples}
        if self.TOPICS is TOPICS:
            self.assertFalse(heard & set(FORCE_TOPICS), heard & set(FORCE_TOPICS))
            return
        for topic, recording, frame in ((f"rt/{NAMESPACE}/slave/wrench", "slave_wrench.csv", "titan_base"),
                                        (f"rt/{NAMESPACE}/master/force", "master_force.csv", "wam_base")):
            rows = {int(r["measured_t_ns"]): r for r in self._csv(recording)}
            messages = self.of(topic)
            matched = [(m, rows[stamp_ns(m["header"])]) for m in messages if stamp_ns(m["header"]) in rows]
            self.assertGreater(len(matched), 100, f"{topic}: {len(matched)} of {len(messages)} stamps recorded")
            pressing = 0
            for m, row in matched:
                self.assertEqual(m["header"]["frame_id"], frame)
                w = m["wrench"]
                np.testing.assert_allclose([w["force"][k] for k in "xyz"] + [w["torque"][k] for k in "xyz"],
                                           [float(row[k]) for k in ("fx", "fy", "fz", "tx", "ty", "tz")], atol=1e-8)
                pressing += math.sqrt(sum(w["force"][k] ** 2 for k in "xyz")) > 0.5
            self.assertGreater(pressing, 5, f"{topic}: no contact force mirrored: vacuous")


class Ros2MirrorOfAContact(Ros2MirrorOfADemo):
    """The contact scenario with force feedback (config/deployments/local_force_feedback.yaml), the
    hand pushing for 6 s: everything above, and the two wrench topics."""
    NAME = "ros2_mirror_contact"
    DEPLOYMENT = "config/deployments/local_force_feedback.yaml"
    TOPICS = {**TOPICS, **FORCE_TOPICS}

    @classmethod
    def scenario(cls):
        # The wall scenario, its hold long enough for the 30 Hz checks above (150 samples).
        work = os.path.join(lh.env_path("TELEOP_ITEST_WORK_DIR"), cls.NAME + "_mirror")
        os.makedirs(work, exist_ok=True)
        source = lh.env_path("TELEOP_SOURCE_DIR")
        with open(os.path.join(source, "config/scenarios/contact_wall_plus_x.yaml")) as f:
            text = f.read()
        path = os.path.join(work, "contact_wall_plus_x_hold.yaml")
        with open(path, "w") as f:
            f.write(re.sub(r"^settle_s: .*$", "settle_s: 6.0", text, flags=re.M))
        return path


class MirrorWritesNothingToTheSystem(unittest.TestCase):
    """Alone on an open system domain, the mirror announces readers of the system's streams and no
    writer at all: DDS discovery, as another vendor's participant sees it."""

    def test_only_readers_on_the_system_domain(self):
        subscriber = os.environ.get("TELEOP_CYCLONE_SUBSCRIBER", "")
        if not subscriber or not os.path.exists(subscriber):
            self.skipTest("no Cyclone DDS subscriber (cyclonedds-dev, cyclonedds-tools)")
        bin_dir = lh.env_path("TELEOP_BIN_DIR")
        domain = (lh.test_domain_id() + 2) % 233
        with tempfile.TemporaryDirectory() as tmp:
            endpoints = os.path.join(tmp, "endpoints.jsonl")
            mirror_out = os.path.join(tmp, "mirror.out")
            with open(mirror_out, "w") as out:
                mirror = subprocess.Popen([os.path.join(bin_dir, "teleop-ros2-mirror"), "--config",
                                           lh.open_deployment(), "--domain-id", str(domain), "--ros-domain-id",
                                           str((domain + 1) % 233)], stdout=out, stderr=subprocess.STDOUT)
            try:
                self.assertTrue(wait_for_line(mirror_out, "topics:", 30), open(mirror_out).read())
                subprocess.run([subscriber, "--domain", str(domain), "--duration", "6", "--out", endpoints,
                                "--endpoints"], check=True, timeout=30)
            finally:
                rc = lh.stop_child(mirror, 20.0)
            self.assertEqual(rc, 0, open(mirror_out).read())
            with open(endpoints) as f:
                seen = [json.loads(line) for line in f if not json.loads(line)["topic"].startswith("DCPS")]
        readers = {e["topic"] for e in seen if e["kind"] == "subscription"}
        writers = [e for e in seen if e["kind"] == "publication"]
        self.assertEqual(readers, {"teleop/master/joint_state", "teleop/slave/joint_state",
                                   "teleop/slave/cartesian_command", "teleop/status"})
        self.assertEqual(writers, [])

    def test_refuses_a_deployment_that_does_not_allow_it(self):
        bin_dir = lh.env_path("TELEOP_BIN_DIR")
        source = lh.env_path("TELEOP_SOURCE_DIR")
        done = subprocess.run([os.path.join(bin_dir, "teleop-ros2-mirror"), "--config",
                               os.path.join(source, "config", "deployments", "two_host_mapper_on_master.yaml")],
                              capture_output=True, text=True, timeout=30)
        self.assertEqual(done.returncode, 1, done.stdout + done.stderr)
        self.assertIn("does not allow the ROS 2 mirror (ros2_mirror.enabled", done.stderr)
        for args in (["--rate-hz", "0"], ["--namespace", "lab//teleop"], ["--namespace", "9lab"]):
            done = subprocess.run([os.path.join(bin_dir, "teleop-ros2-mirror"), *args], capture_output=True,
                                  text=True, timeout=30)
            self.assertEqual(done.returncode, 2, (args, done.stdout + done.stderr))


if __name__ == "__main__":
    lh.unittest_main()
