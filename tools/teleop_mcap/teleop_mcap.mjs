// teleop-mcap: a recording (docs/recordings.md) as MCAP in the ros2 profile: CDR messages with
// ros2msg schemas, so that Foxglove opens it and `ros2 bag play` replays it (docs/ros2.md).
//
//   teleop-mcap RUN_DIR [--out FILE]      (default FILE: RUN_DIR/recording.mcap)
//
// Each recorded sample becomes one message, logged and published at its recorded t_ns (the
// writer's wall clock), its header.stamp the same time:
//   /master/joint_states  sensor_msgs/msg/JointState     master_joint_state.csv (names: the WAM's robot file)
//   /slave/joint_states   sensor_msgs/msg/JointState     slave_joint_state.csv (the Titan's)
//   /master/ee_point      geometry_msgs/msg/PointStamped master_ee.csv (frame master_base; no orientation recorded)
//   /slave/ee_pose        geometry_msgs/msg/PoseStamped  slave_ee.csv (frame slave_base)
//   /slave/target_pose    geometry_msgs/msg/PoseStamped  cartesian_command.csv, the commanded target
//   /slave/target_twist   geometry_msgs/msg/TwistStamped cartesian_command.csv, its twist
//   /slave/wrench         geometry_msgs/msg/WrenchStamped slave_wrench.csv (force feedback: the slave's EE wrench, frame slave_base)
//   /master/force         geometry_msgs/msg/WrenchStamped master_force.csv (force feedback: the force for the master, frame master_base)
//   /diagnostics          diagnostic_msgs/msg/DiagnosticArray  status.csv, one station per message
//   /tf                   tf2_msgs/msg/TFMessage         each joint-state row: its arm's revolute joints
//   /tf_static            tf2_msgs/msg/TFMessage         once: world -> both bases, every fixed joint
//   /master/robot_description, /slave/robot_description  std_msgs/msg/String  once: the URDF
// TF and the URDF come from `teleop-kin urdf` (TELEOP_KIN, set by build/bin/teleop-mcap); poses
// are in the URDF base frames (wam_base, titan_base). The latched topics carry rosbag2's
// offered_qos_profiles (reliable, transient local), so `ros2 bag play` latches them again.
// Quaternions are written in ROS order (x, y, z, w); the recording has (w, x, y, z).
import { execFile } from "node:child_process";
import { open, readFile } from "node:fs/promises";
import { promisify } from "node:util";
import { isAbsolute, join, resolve } from "node:path";

import { MessageWriter } from "@foxglove/rosmsg2-serialization";
import { McapWriter } from "@mcap/core";
import { parse as parseYaml } from "yaml";

import { parsedDefinitions, schemaText } from "./ros2_messages.mjs";
import { movingTransforms, parseUrdf, placement, staticTransforms } from "./urdf_tf.mjs";
// The declared defaults of every config key (teleop-params --json), bundled in at build time.
import parameters from "../../config/parameters.json";

const USAGE = `usage: teleop-mcap RUN_DIR [--out FILE]

Writes the recording in RUN_DIR (teleop-launch --out) as MCAP in the ros2 profile (CDR messages,
ros2msg schemas): joint states, EE poses, the commanded target and twist, the force feedback's
wrenches, and the stations' Status as diagnostics (docs/ros2.md). FILE defaults to RUN_DIR/recording.mcap.`;

class InputError extends Error {}

function parseArgs(argv) {
  const args = { runDir: null, out: null };
  for (let i = 0; i < argv.length; ++i) {
    const a = argv[i];
    if (a === "--help" || a === "-h") {
      console.log(USAGE);
      process.exit(0);
    } else if (a === "--out") {
      if (i + 1 >= argv.length) throw new InputError("--out needs a file");
      args.out = argv[++i];
    } else if (a.startsWith("-")) {
      throw new InputError(`unknown option ${a}`);
    } else if (args.runDir === null) {
      args.runDir = a;
    } else {
      throw new InputError(`one RUN_DIR only (also got ${a})`);
    }
  }
  if (args.runDir === null) throw new InputError("no RUN_DIR");
  args.out ??= join(args.runDir, "recording.mcap");
  return args;
}

/** The rows of a recorded CSV (RFC 4180 quoting) as objects by column name. */
async function readCsv(path, required = true) {
  let text;
  try {
    text = await readFile(path, "utf8");
  } catch (e) {
    if (!required && e.code === "ENOENT") return [];
    throw new InputError(`${path}: ${e.message}`);
  }
  const records = [];
  let row = [], field = "", quoted = false;
  for (let i = 0; i < text.length; ++i) {
    const c = text[i];
    if (quoted) {
      if (c === '"' && text[i + 1] === '"') {
        field += '"';
        ++i;
      } else if (c === '"') {
        quoted = false;
      } else {
        field += c;
      }
    } else if (c === '"') {
      quoted = true;
    } else if (c === ",") {
      row.push(field);
      field = "";
    } else if (c === "\n") {
      row.push(field);
      records.push(row);
      row = [];
      field = "";
    } else if (c !== "\r") {
      field += c;
    }
  }
  // A last row without its newline is one a killed launcher cut short: left out.
  if (!records.length) throw new InputError(`${path}: empty (no header)`);
  const header = records[0];
  const rows = [];
  for (let r = 1; r < records.length; ++r) {
    if (records[r].length !== header.length) {
      throw new InputError(`${path}:${r + 1}: ${records[r].length} fields, the header has ${header.length}`);
    }
    rows.push(Object.fromEntries(header.map((h, i) => [h, records[r][i]])));
  }
  return rows;
}

function number(row, key, path) {
  const v = Number(row[key]);
  if (row[key] === undefined || row[key] === "" || Number.isNaN(v)) throw new InputError(`${path}: ${key} = '${row[key]}' is not a number`);
  return v;
}

function timeNs(text, path) {
  if (!/^[0-9]+$/.test(text ?? "")) throw new InputError(`${path}: t_ns = '${text}' is not a time in ns`);
  return BigInt(text);
}

function stampOf(t) {
  return { sec: Number(t / 1000000000n), nanosec: Number(t % 1000000000n) };
}

async function jointNames(robotFile) {
  let doc;
  try {
    doc = parseYaml(await readFile(robotFile, "utf8"));
  } catch (e) {
    throw new InputError(`${robotFile}: ${e.message}`);
  }
  if (!doc || !Array.isArray(doc.joints)) throw new InputError(`${robotFile}: no joints list`);
  return doc.joints.map((j) => String(j.name));
}

/** The URDF text and its parsed joints of a robot file (teleop-kin urdf). */
async function urdfOf(robotFile) {
  const kin = process.env.TELEOP_KIN;
  if (!kin) throw new InputError("TELEOP_KIN is not set: run teleop-mcap through build/bin/teleop-mcap");
  let text;
  try {
    text = (await promisify(execFile)(kin, ["urdf", "--robot", robotFile], { maxBuffer: 1 << 24 })).stdout;
  } catch (e) {
    throw new InputError(`teleop-kin urdf --robot ${robotFile}: ${e.stderr || e.message}`);
  }
  return { text, ...parseUrdf(text) };
}

// rosbag2's offered_qos_profiles of a latched topic (reliable, transient local, keep last 1).
const LATCHED_QOS = `- history: 1
  depth: 1
  reliability: 1
  durability: 1
  deadline:
    sec: 2147483647
    nsec: 4294967295
  lifespan:
    sec: 2147483647
    nsec: 4294967295
  liveliness: 1
  liveliness_lease_duration:
    sec: 2147483647
    nsec: 4294967295
  avoid_ros_namespace_conventions: false
`;

// As teleop-ros2-mirror: a running station is OK, holding WARN, stopped ERROR; a state word not
// known here STALE.
const DIAGNOSTIC_LEVEL = { starting: 0, idle: 0, engaged: 0, holding: 1, estopped: 2, fault: 2 };
const DIAGNOSTIC_KEYS = ["hold_reason", "solver_status", "residual", "tracking_error_m", "received", "rejected", "stale",
                         "future", "foreign_writer", "unsafe", "dropped", "estop_latched_ns", "commands_refused", "secured"];

async function main() {
  const args = parseArgs(process.argv.slice(2));
  const runDir = args.runDir;
  let run;
  try {
    run = JSON.parse(await readFile(join(runDir, "run.json"), "utf8"));
  } catch (e) {
    throw new InputError(`${join(runDir, "run.json")}: ${e.message} (is ${runDir} a teleop-launch recording?)`);
  }
  const robotPath = (p) => (isAbsolute(p) ? p : resolve(runDir, p));
  const masterNames = await jointNames(robotPath(run.master_robot));
  const slaveNames = await jointNames(robotPath(run.slave_robot));
  const masterUrdf = await urdfOf(robotPath(run.master_robot));
  const slaveUrdf = await urdfOf(robotPath(run.slave_robot));
  const masterBase = `${masterUrdf.robot}_base`, slaveBase = `${slaveUrdf.robot}_base`;

  const messages = [];  // {topic, tNs (BigInt), msg}
  const add = (topic, tNs, msg) => messages.push({ topic, tNs, msg });
  const header = (tNs, frame) => ({ stamp: stampOf(tNs), frame_id: frame });
  const csv = (name) => join(runDir, name);

  for (const [file, topic, names, urdf] of [["master_joint_state.csv", "/master/joint_states", masterNames, masterUrdf],
                                            ["slave_joint_state.csv", "/slave/joint_states", slaveNames, slaveUrdf]]) {
    for (const row of await readCsv(csv(file))) {
      const t = timeNs(row.t_ns, csv(file));
      const position = names.map((_, j) => number(row, `q${j + 1}`, csv(file)));
      add(topic, t, { header: header(t, ""), name: names, position, velocity: [], effort: [] });
      let transforms;
      try {
        transforms = movingTransforms(urdf, names, position, stampOf(t));
      } catch (e) {
        throw new InputError(`${csv(file)}: ${e.message}`);
      }
      add("/tf", t, { transforms });
    }
  }
  for (const row of await readCsv(csv("master_ee.csv"))) {
    const p = (k) => number(row, k, csv("master_ee.csv"));
    const t = timeNs(row.t_ns, csv("master_ee.csv"));
    add("/master/ee_point", t, { header: header(t, masterBase), point: { x: p("x"), y: p("y"), z: p("z") } });
  }
  const pose = (row, path) => {
    const p = (k) => number(row, k, path);
    return { position: { x: p("x"), y: p("y"), z: p("z") }, orientation: { x: p("qx"), y: p("qy"), z: p("qz"), w: p("qw") } };
  };
  for (const row of await readCsv(csv("slave_ee.csv"))) {
    const t = timeNs(row.t_ns, csv("slave_ee.csv"));
    add("/slave/ee_pose", t, { header: header(t, slaveBase), pose: pose(row, csv("slave_ee.csv")) });
  }
  for (const row of await readCsv(csv("cartesian_command.csv"))) {
    const path = csv("cartesian_command.csv");
    const p = (k) => number(row, k, path);
    const t = timeNs(row.t_ns, path);
    add("/slave/target_pose", t, { header: header(t, slaveBase), pose: pose(row, path) });
    add("/slave/target_twist", t, {
      header: header(t, slaveBase),
      twist: { linear: { x: p("vx"), y: p("vy"), z: p("vz") }, angular: { x: p("wx"), y: p("wy"), z: p("wz") } },
    });
  }
  // Force feedback's two streams (header-only files, or none in older recordings, without it).
  for (const [file, topic, frame] of [["slave_wrench.csv", "/slave/wrench", slaveBase],
                                      ["master_force.csv", "/master/force", masterBase]]) {
    for (const row of await readCsv(csv(file), false)) {
      const p = (k) => number(row, k, csv(file));
      const t = timeNs(row.t_ns, csv(file));
      add(topic, t, { header: header(t, frame), wrench: { force: { x: p("fx"), y: p("fy"), z: p("fz") },
                                                          torque: { x: p("tx"), y: p("ty"), z: p("tz") } } });
    }
  }
  for (const row of await readCsv(csv("status.csv"), false)) {
    const values = DIAGNOSTIC_KEYS.filter((k) => k in row).map((k) => ({ key: k, value: row[k] }));
    const t = timeNs(row.t_ns, csv("status.csv"));
    add("/diagnostics", t, {
      header: header(t, ""),
      status: [{ level: DIAGNOSTIC_LEVEL[row.state] ?? 3, name: `teleop/${row.station}`,
                 message: row.message ? `${row.state}: ${row.message}` : row.state, hardware_id: row.station, values }],
    });
  }
  // Time order across topics (each file is in arrival order, which may differ from t_ns by a little).
  messages.sort((a, b) => (a.tNs < b.tNs ? -1 : a.tNs > b.tNs ? 1 : 0));
  // The latched topics once, at the start: the two URDFs, the fixed joints, and both bases in
  // "world" (the slave's base; the master beside it, turned by the index rotation; docs/ros2.md).
  if (messages.length) {
    const t0 = messages[0].tNs;
    const rotation = run.slave_base_R_master_base ?? [[1, 0, 0], [0, 1, 0], [0, 0, 1]];
    // Older recordings do not carry it: the deployment key's declared default.
    const offset = run.master_base_offset_m ?? JSON.parse(parameters.deployment.ros2_mirror.master_base_offset_m.default);
    messages.unshift(
      { topic: "/master/robot_description", tNs: t0, msg: { data: masterUrdf.text } },
      { topic: "/slave/robot_description", tNs: t0, msg: { data: slaveUrdf.text } },
      { topic: "/tf_static", tNs: t0, msg: { transforms: [
        placement(slaveBase, [[1, 0, 0], [0, 1, 0], [0, 0, 1]], [0, 0, 0], stampOf(t0)),
        placement(masterBase, rotation, offset, stampOf(t0)),
        ...staticTransforms(masterUrdf, stampOf(t0)), ...staticTransforms(slaveUrdf, stampOf(t0))] } });
  }

  const types = {
    "/master/joint_states": "sensor_msgs/JointState", "/slave/joint_states": "sensor_msgs/JointState",
    "/master/ee_point": "geometry_msgs/PointStamped", "/slave/ee_pose": "geometry_msgs/PoseStamped",
    "/slave/target_pose": "geometry_msgs/PoseStamped", "/slave/target_twist": "geometry_msgs/TwistStamped",
    "/slave/wrench": "geometry_msgs/WrenchStamped", "/master/force": "geometry_msgs/WrenchStamped",
    "/diagnostics": "diagnostic_msgs/DiagnosticArray", "/tf": "tf2_msgs/TFMessage",
    "/tf_static": "tf2_msgs/TFMessage", "/master/robot_description": "std_msgs/String",
    "/slave/robot_description": "std_msgs/String",
  };
  const latched = new Set(["/tf_static", "/master/robot_description", "/slave/robot_description"]);
  const file = await open(args.out, "w");
  let position = 0n;
  const writable = {
    write: async (buffer) => {
      await file.write(buffer);
      position += BigInt(buffer.byteLength);
    },
    position: () => position,
  };
  const writer = new McapWriter({ writable });
  await writer.start({ profile: "ros2", library: "teleop-mcap 0.1.0" });
  const schemas = new Map(), channels = new Map(), serializers = new Map();
  for (const [topic, type] of Object.entries(types)) {
    if (!messages.some((m) => m.topic === topic)) continue;
    const [pkg, name] = type.split("/");
    const rosName = `${pkg}/msg/${name}`;
    if (!schemas.has(type)) {
      const text = schemaText(type);
      schemas.set(type, await writer.registerSchema({ name: rosName, encoding: "ros2msg", data: new TextEncoder().encode(text) }));
      serializers.set(type, new MessageWriter(parsedDefinitions(type)));
    }
    channels.set(topic, await writer.registerChannel({ topic, schemaId: schemas.get(type), messageEncoding: "cdr",
      metadata: new Map(latched.has(topic) ? [["offered_qos_profiles", LATCHED_QOS]] : []) }));
  }
  const sequences = new Map();
  for (const m of messages) {
    const sequence = (sequences.get(m.topic) ?? 0) + 1;
    sequences.set(m.topic, sequence);
    await writer.addMessage({ channelId: channels.get(m.topic), sequence, logTime: m.tNs, publishTime: m.tNs,
                              data: serializers.get(types[m.topic]).writeMessage(m.msg) });
  }
  await writer.addMetadata({ name: "teleop_run", metadata: new Map(Object.entries({
    scenario: String(run.scenario ?? ""), deployment_file: String(run.deployment_file ?? ""),
    result: String(run.result ?? ""), master_robot: String(run.master_robot), slave_robot: String(run.slave_robot),
  })) });
  await writer.end();
  await file.close();
  const counts = [...sequences.entries()].map(([t, n]) => `${t} ${n}`).join(", ");
  console.log(`teleop-mcap: ${messages.length} messages to ${args.out} (${counts})`);
}

main().catch((e) => {
  console.error(`teleop-mcap: ${e instanceof InputError ? e.message : e.stack}`);
  process.exit(e instanceof InputError ? 2 : 1);
});
