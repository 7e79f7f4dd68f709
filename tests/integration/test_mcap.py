#!/usr/bin/python3
"""A recording as MCAP (docs/ros2.md, issue 24): the demo is run with teleop-launch, teleop-mcap
writes its recording as MCAP, and this test reads the file back with a reader of its own (the MCAP
records and the CDR encoding parsed here from their specifications, not with the library that
wrote them) and compares every message with the CSV recording:

    TELEOP_BIN_DIR=build/bin TELEOP_ITEST_DOMAIN=193 /usr/bin/python3 tests/integration/test_mcap.py -v

- the file is MCAP (magic at both ends, a Header of profile "ros2", a Footer), every chunk
  uncompressed with its CRC right, every schema "ros2msg" with its dependencies, every channel
  "cdr";
- one message per recorded row on each topic, in time order, with log and publish time and
  header.stamp equal to the row's t_ns;
- joint states: the robot files' joint names and exactly the recorded joints; poses: exactly the
  recorded positions and quaternions, in ROS order (x, y, z, w); the command's twist; each Status
  row one DiagnosticStatus (level, name, message, values);
- TF: one /tf message per recorded joint state (the URDF's revolute joints), one /tf_static
  (world -> both bases, every fixed joint); composed along the slave's chain it gives the recorded
  slave EE; each robot_description is `teleop-kin urdf` of the robot file;
- with force feedback (the wall scenario): /slave/wrench and /master/force, exactly the recorded
  wrenches; without it neither topic;
- bad input: no RUN_DIR, a folder without run.json, an unknown option: exit 2 with a message.
"""
import os
import struct
import subprocess
import sys
import unittest
import zlib

import numpy as np

sys.path.insert(0, os.path.dirname(os.path.realpath(__file__)))

import launch_harness as lh  # noqa: E402

MAGIC = b"\x89MCAP0\r\n"
OP_HEADER, OP_FOOTER, OP_SCHEMA, OP_CHANNEL, OP_MESSAGE, OP_CHUNK = 0x01, 0x02, 0x03, 0x04, 0x05, 0x06


class Bytes:
    """Little-endian reads from a byte string (MCAP's records)."""

    def __init__(self, data):
        self.data, self.at = data, 0

    def take(self, n):
        if self.at + n > len(self.data):
            raise ValueError(f"record cut short: {n} bytes wanted at {self.at} of {len(self.data)}")
        out = self.data[self.at:self.at + n]
        self.at += n
        return out

    def u8(self):
        return self.take(1)[0]

    def u16(self):
        return struct.unpack("<H", self.take(2))[0]

    def u32(self):
        return struct.unpack("<I", self.take(4))[0]

    def u64(self):
        return struct.unpack("<Q", self.take(8))[0]

    def string(self):
        return self.take(self.u32()).decode("utf-8")

    def done(self):
        return self.at >= len(self.data)


def read_mcap(path):
    """(header, schemas {id: (name, encoding, text)}, channels {id: (topic, schema_id, encoding)},
    messages [(channel_id, sequence, log_time, publish_time, data)], footer seen)."""
    with open(path, "rb") as f:
        data = f.read()
    assert data[:8] == MAGIC and data[-8:] == MAGIC, "not an MCAP file (magic)"
    header, schemas, channels, messages = None, {}, {}, []
    footer = False

    def records(body, in_chunk):
        nonlocal header, footer
        r = Bytes(body)
        while not r.done():
            op, length = r.u8(), r.u64()
            content = Bytes(r.take(length))
            if op == OP_HEADER:
                header = (content.string(), content.string())
            elif op == OP_FOOTER:
                footer = True
                return
            elif op == OP_SCHEMA:
                sid, name, encoding = content.u16(), content.string(), content.string()
                schemas[sid] = (name, encoding, content.take(content.u32()).decode("utf-8"))
            elif op == OP_CHANNEL:
                cid, sid, topic, encoding = content.u16(), content.u16(), content.string(), content.string()
                channels[cid] = (topic, sid, encoding)
            elif op == OP_MESSAGE:
                cid, seq, log_time, publish_time = content.u16(), content.u32(), content.u64(), content.u64()
                messages.append((cid, seq, log_time, publish_time, content.data[content.at:]))
            elif op == OP_CHUNK and not in_chunk:
                content.u64(), content.u64()
                size, crc, compression = content.u64(), content.u32(), content.string()
                inner = content.take(content.u64())
                assert compression == "", f"a chunk compressed with {compression!r}"
                assert len(inner) == size, "chunk size"
                assert crc == 0 or zlib.crc32(inner) == crc, "chunk CRC"
                records(inner, True)
            # other records (indexes, statistics, metadata, summary offsets, data end): not needed

    records(data[8:-8], False)
    return header, schemas, channels, messages, footer


class Cdr:
    """XCDR1 little-endian (the ROS 2 'cdr' encoding): a 4-byte encapsulation header, then fields
    aligned to their size from the end of it."""

    def __init__(self, data):
        assert data[:2] == b"\x00\x01", f"not little-endian plain CDR: {data[:4].hex()}"
        self.data, self.at = data[4:], 0

    def align(self, n):
        self.at = (self.at + n - 1) // n * n

    def fmt(self, code, size):
        self.align(size)
        value = struct.unpack_from("<" + code, self.data, self.at)[0]
        self.at += size
        return value

    def i32(self):
        return self.fmt("i", 4)

    def u32(self):
        return self.fmt("I", 4)

    def f64(self):
        return self.fmt("d", 8)

    def byte(self):
        return self.fmt("B", 1)

    def string(self):
        n = self.u32()
        text = self.data[self.at:self.at + n - 1].decode("utf-8")
        assert self.data[self.at + n - 1] == 0, "string without its NUL"
        self.at += n
        return text

    def header(self):
        return (self.i32(), self.u32(), self.string())

    def f64s(self):
        return [self.f64() for _ in range(self.u32())]

    def point(self):
        return (self.f64(), self.f64(), self.f64())


def decode_transform(c):
    header, child = c.header(), c.string()
    return {"parent": header[2], "stamp": header[0] * 1_000_000_000 + header[1], "child": child,
            "translation": c.point(), "rotation": (c.f64(), c.f64(), c.f64(), c.f64())}


def decode(type_name, data):
    c = Cdr(data)
    if type_name == "tf2_msgs/msg/TFMessage":
        return None, {"transforms": [decode_transform(c) for _ in range(c.u32())]}
    if type_name == "std_msgs/msg/String":
        return None, {"data": c.string()}
    h = c.header()
    if type_name == "sensor_msgs/msg/JointState":
        names = [c.string() for _ in range(c.u32())]
        return h, {"name": names, "position": c.f64s(), "velocity": c.f64s(), "effort": c.f64s()}
    if type_name == "geometry_msgs/msg/PointStamped":
        return h, {"point": c.point()}
    if type_name == "geometry_msgs/msg/PoseStamped":
        return h, {"position": c.point(), "orientation": (c.f64(), c.f64(), c.f64(), c.f64())}
    if type_name == "geometry_msgs/msg/TwistStamped":
        return h, {"linear": c.point(), "angular": c.point()}
    if type_name == "geometry_msgs/msg/WrenchStamped":
        return h, {"force": c.point(), "torque": c.point()}
    if type_name == "diagnostic_msgs/msg/DiagnosticArray":
        status = []
        for _ in range(c.u32()):
            level, name, message, hardware_id = c.byte(), c.string(), c.string(), c.string()
            values = {c.string(): c.string() for _ in range(c.u32())}
            status.append({"level": level, "name": name, "message": message, "hardware_id": hardware_id,
                           "values": values})
        return h, {"status": status}
    raise AssertionError(f"unexpected type {type_name}")


def matrix(transform):
    """4x4 of a decoded TransformStamped (translation, rotation x, y, z, w)."""
    x, y, z, w = transform["rotation"]
    m = np.eye(4)
    m[:3, :3] = [[1 - 2 * (y * y + z * z), 2 * (x * y - z * w), 2 * (x * z + y * w)],
                 [2 * (x * y + z * w), 1 - 2 * (x * x + z * z), 2 * (y * z - x * w)],
                 [2 * (x * z - y * w), 2 * (y * z + x * w), 1 - 2 * (x * x + y * y)]]
    m[:3, 3] = transform["translation"]
    return m


def csv_rows(path):
    import csv
    with open(path, newline="") as f:
        rows = list(csv.DictReader(f))
    return sorted(rows, key=lambda r: int(r["t_ns"]))  # stable: the writer's order for equal times


def joint_names(robot_file):
    import yaml
    with open(robot_file) as f:
        return [str(j["name"]) for j in yaml.safe_load(f)["joints"]]


def record_as_mcap(test_class, name, scenario, deployment):
    """Runs `scenario` on `deployment`, writes its recording as MCAP with teleop-mcap and reads it
    back into test_class: run_, result (teleop-mcap's), header, schemas, channels, messages,
    footer. Skips the class when teleop-mcap was not built."""
    test_class.tool = os.path.join(lh.env_path("TELEOP_BIN_DIR"), "teleop-mcap")
    if not os.path.exists(test_class.tool):
        raise unittest.SkipTest(f"{test_class.tool} not built (node/npm missing: deploy/install_deps.sh)")
    test_class.run_ = lh.LaunchRun(name, scenario, lh.test_domain_id(), deployment=deployment).run()
    test_class.mcap = os.path.join(test_class.run_.out_dir, "recording.mcap")
    test_class.result = subprocess.run([test_class.tool, test_class.run_.out_dir], capture_output=True, text=True,
                                       timeout=120)
    (test_class.header, test_class.schemas, test_class.channels, test_class.messages,
     test_class.footer) = read_mcap(test_class.mcap)


class McapOfADemo(unittest.TestCase):
    @classmethod
    def setUpClass(cls):
        record_as_mcap(cls, "mcap_demo", "config/scenarios/demo.yaml", lh.open_deployment())

    def by_topic(self, topic):
        ids = [cid for cid, (t, _, _) in self.channels.items() if t == topic]
        self.assertEqual(len(ids), 1, f"channels of {topic}: {ids}")
        schema = self.schemas[self.channels[ids[0]][1]][0]
        msgs = sorted((m for m in self.messages if m[0] == ids[0]), key=lambda m: m[1])
        return [(m[2], m[3], *decode(schema, m[4])) for m in msgs]

    def test_a_ros2_mcap_file(self):
        self.assertEqual(self.run_.returncode, 0, self.run_.describe())
        self.assertEqual(self.result.returncode, 0, self.result.stderr)
        self.assertEqual(self.header[0], "ros2")
        self.assertTrue(self.footer, "no Footer record")
        for name, encoding, text in self.schemas.values():
            self.assertEqual(encoding, "ros2msg", name)
            self.assertIn("/msg/", name)
            if name != "std_msgs/msg/String":  # the one type here without a header
                self.assertIn("MSG: std_msgs/msg/Header", text, name)
                self.assertIn("MSG: builtin_interfaces/msg/Time", text, name)
        self.assertEqual({e for _, _, e in self.channels.values()}, {"cdr"})
        log_times = [m[2] for m in self.messages]
        self.assertEqual(log_times, sorted(log_times), "messages not in time order")

    def check_stamps(self, decoded, rows):
        self.assertEqual(len(decoded), len(rows), "one message per recorded row")
        self.assertGreater(len(rows), 100, "hardly any rows: vacuous")
        for (log_time, publish_time, (sec, nanosec, _), _), row in zip(decoded, rows):
            t = int(row["t_ns"])
            self.assertEqual((log_time, publish_time, sec * 1_000_000_000 + nanosec), (t, t, t))

    def test_joint_states_are_the_recorded_joints(self):
        info = self.run_.run_json()
        for topic, file, robot in (("/master/joint_states", "master_joint_state.csv", info["master_robot"]),
                                   ("/slave/joint_states", "slave_joint_state.csv", info["slave_robot"])):
            rows = csv_rows(self.run_.path(file))
            decoded = self.by_topic(topic)
            self.check_stamps(decoded, rows)
            names = joint_names(robot)
            for (_, _, _, msg), row in zip(decoded, rows):
                self.assertEqual(msg["name"], names)
                self.assertEqual(msg["position"], [float(row[f"q{j + 1}"]) for j in range(len(names))])

    def test_poses_in_ros_order(self):
        for topic, file in (("/slave/ee_pose", "slave_ee.csv"), ("/slave/target_pose", "cartesian_command.csv")):
            rows = csv_rows(self.run_.path(file))
            decoded = self.by_topic(topic)
            self.check_stamps(decoded, rows)
            for (_, _, (_, _, frame), msg), row in zip(decoded, rows):
                self.assertEqual(frame, "titan_base")
                self.assertEqual(msg["position"], tuple(float(row[k]) for k in ("x", "y", "z")))
                self.assertEqual(msg["orientation"], tuple(float(row[k]) for k in ("qx", "qy", "qz", "qw")))
        rows = csv_rows(self.run_.path("master_ee.csv"))
        decoded = self.by_topic("/master/ee_point")
        self.check_stamps(decoded, rows)
        for (_, _, (_, _, frame), msg), row in zip(decoded, rows):
            self.assertEqual(frame, "wam_base")
            self.assertEqual(msg["point"], tuple(float(row[k]) for k in ("x", "y", "z")))
        rows = csv_rows(self.run_.path("cartesian_command.csv"))
        decoded = self.by_topic("/slave/target_twist")
        self.check_stamps(decoded, rows)
        for (_, _, _, msg), row in zip(decoded, rows):
            self.assertEqual(msg["linear"] + msg["angular"], tuple(float(row[k]) for k in ("vx", "vy", "vz", "wx", "wy", "wz")))

    def test_status_as_diagnostics(self):
        rows = csv_rows(self.run_.path("status.csv"))
        decoded = self.by_topic("/diagnostics")
        self.assertEqual(len(decoded), len(rows))
        levels = {"starting": 0, "idle": 0, "engaged": 0, "holding": 1, "estopped": 2, "fault": 2}
        for (_, _, _, msg), row in zip(decoded, rows):
            (status,) = msg["status"]
            self.assertEqual(status["name"], "teleop/" + row["station"])
            self.assertEqual(status["level"], levels.get(row["state"], 3))
            self.assertTrue(status["message"].startswith(row["state"]), status["message"])
            self.assertEqual(status["values"]["received"], row["received"])
        self.assertIn("engaged", {r["state"] for r in rows}, "the run never engaged: vacuous")

    def test_tf_and_robot_description(self):
        """TF as robot_state_publisher would send it from the URDF: composed along the slave's chain
        at each recorded slave joint state it gives the recorded slave EE of the same sample."""
        info = self.run_.run_json()
        kin = os.path.join(lh.env_path("TELEOP_BIN_DIR"), "teleop-kin")
        strip = lambda text: "\n".join(l for l in text.splitlines() if not l.startswith("<!--"))  # noqa: E731
        for side in ("master", "slave"):
            (description,) = self.by_topic(f"/{side}/robot_description")
            urdf = subprocess.run([kin, "urdf", "--robot", info[f"{side}_robot"]], capture_output=True, text=True,
                                  check=True).stdout
            self.assertEqual(strip(description[3]["data"]), strip(urdf))
        (static,) = self.by_topic("/tf_static")
        tree = {t["child"]: t for t in static[3]["transforms"]}
        self.assertEqual(tree["titan_base"]["parent"], "world")
        self.assertEqual(tree["wam_base"]["parent"], "world")
        np.testing.assert_allclose(matrix(tree["wam_base"])[:3, :3], np.array(info["slave_base_R_master_base"]),
                                   atol=1e-12)
        np.testing.assert_allclose(tree["wam_base"]["translation"], info["master_base_offset_m"], atol=1e-12)
        fixed = sum(1 for side in ("master", "slave") for line in subprocess.run(
            [kin, "urdf", "--robot", info[f"{side}_robot"]], capture_output=True, text=True,
            check=True).stdout.splitlines() if 'type="fixed"' in line)
        self.assertEqual(len(tree), fixed + 2, "tf_static: every fixed joint and the two bases")
        moving = self.by_topic("/tf")
        joint_rows = len(csv_rows(self.run_.path("master_joint_state.csv"))) + len(
            csv_rows(self.run_.path("slave_joint_state.csv")))
        self.assertEqual(len(moving), joint_rows, "one /tf message per recorded joint state")
        for robot, ee_file, with_orientation in (("titan", "slave_ee.csv", True), ("wam", "master_ee.csv", False)):
            rows = {int(r["t_ns"]): r for r in csv_rows(self.run_.path(ee_file))}
            checked = 0
            for log_time, _, _, msg in moving:
                if not msg["transforms"][0]["child"].startswith(robot + "_") or log_time not in rows:
                    continue
                frames = {**tree, **{t["child"]: t for t in msg["transforms"]}}
                frame, base_T_ee = f"{robot}_ee", np.eye(4)
                while frame != f"{robot}_base":
                    base_T_ee = matrix(frames[frame]) @ base_T_ee
                    frame = frames[frame]["parent"]
                row = rows[log_time]
                np.testing.assert_allclose(base_T_ee[:3, 3], [float(row[k]) for k in "xyz"], atol=1e-6)
                if with_orientation:  # the recorded EE quaternion (w, x, y, z), 10 digits
                    recorded = matrix({"translation": (0, 0, 0),
                                       "rotation": tuple(float(row[k]) for k in ("qx", "qy", "qz", "qw"))})
                    np.testing.assert_allclose(base_T_ee[:3, :3], recorded[:3, :3], atol=1e-6)
                checked += 1
            self.assertGreater(checked, 100, f"{robot}: TF samples with a recorded EE: vacuous")

    def test_no_force_streams_without_force_feedback(self):
        topics = {t for t, _, _ in self.channels.values()}
        self.assertFalse(topics & {"/slave/wrench", "/master/force"}, topics)

    def test_bad_input_is_refused_with_a_message(self):
        for args, wanted in (([], "no RUN_DIR"), (["/nonexistent-run"], "run.json"),
                             ([self.run_.out_dir, "--frobnicate"], "unknown option")):
            result = subprocess.run([self.tool, *args], capture_output=True, text=True, timeout=60)
            self.assertEqual(result.returncode, 2, (args, result.stderr))
            self.assertIn(wanted, result.stderr)


class McapOfAContact(unittest.TestCase):
    """With force feedback (the wall scenario): the slave's wrench and the force for the master as
    WrenchStamped, one message per recorded row, exactly the recorded values, each in its base."""

    @classmethod
    def setUpClass(cls):
        record_as_mcap(cls, "mcap_contact", "config/scenarios/contact_wall_plus_x.yaml",
                       "config/deployments/local_force_feedback.yaml")

    by_topic = McapOfADemo.by_topic
    check_stamps = McapOfADemo.check_stamps

    def test_wrenches_are_the_recorded_ones(self):
        self.assertEqual(self.run_.returncode, 0, self.run_.describe())
        self.assertEqual(self.result.returncode, 0, self.result.stderr)
        for topic, file, frame in (("/slave/wrench", "slave_wrench.csv", "titan_base"),
                                   ("/master/force", "master_force.csv", "wam_base")):
            rows = csv_rows(self.run_.path(file))
            decoded = self.by_topic(topic)
            self.check_stamps(decoded, rows)
            pressing = 0
            for (_, _, (_, _, got_frame), msg), row in zip(decoded, rows):
                self.assertEqual(got_frame, frame)
                self.assertEqual(msg["force"] + msg["torque"],
                                 tuple(float(row[k]) for k in ("fx", "fy", "fz", "tx", "ty", "tz")))
                pressing += np.linalg.norm(msg["force"]) > 0.5
            self.assertGreater(pressing, 5, f"{topic}: no contact force: vacuous")


if __name__ == "__main__":
    lh.unittest_main()
