// The ROS 2 message definitions (ros2/common_interfaces, rcl_interfaces: builtin_interfaces)
// of the types a recording is written as, keyed "pkg/Type". A schema is the type's own text
// followed by every type it uses, each after a line of 80 "=" and "MSG: pkg/msg/Type" (the
// ros2msg encoding of rosbag2's docs/message_definition_encoding.md).
import { parse as parseDefinition } from "@foxglove/rosmsg";

export const DEFINITIONS = {
  "builtin_interfaces/Time": "int32 sec\nuint32 nanosec\n",
  "diagnostic_msgs/DiagnosticArray": "std_msgs/Header header\nDiagnosticStatus[] status\n",
  "diagnostic_msgs/DiagnosticStatus": "byte OK=0\nbyte WARN=1\nbyte ERROR=2\nbyte STALE=3\n\nbyte level\nstring name\nstring message\nstring hardware_id\nKeyValue[] values\n",
  "diagnostic_msgs/KeyValue": "string key\nstring value\n",
  "geometry_msgs/Point": "float64 x\nfloat64 y\nfloat64 z\n",
  "geometry_msgs/PointStamped": "std_msgs/Header header\nPoint point\n",
  "geometry_msgs/Pose": "Point position\nQuaternion orientation\n",
  "geometry_msgs/PoseStamped": "std_msgs/Header header\nPose pose\n",
  "geometry_msgs/Transform": "Vector3 translation\nQuaternion rotation\n",
  "geometry_msgs/TransformStamped": "std_msgs/Header header\nstring child_frame_id\nTransform transform\n",
  "geometry_msgs/Quaternion": "float64 x 0\nfloat64 y 0\nfloat64 z 0\nfloat64 w 1\n",
  "geometry_msgs/Twist": "Vector3  linear\nVector3  angular\n",
  "geometry_msgs/TwistStamped": "std_msgs/Header header\nTwist twist\n",
  "geometry_msgs/Vector3": "float64 x\nfloat64 y\nfloat64 z\n",
  "geometry_msgs/Wrench": "Vector3  force\nVector3  torque\n",
  "geometry_msgs/WrenchStamped": "std_msgs/Header header\nWrench wrench\n",
  "sensor_msgs/JointState": "std_msgs/Header header\n\nstring[] name\nfloat64[] position\nfloat64[] velocity\nfloat64[] effort\n",
  "std_msgs/Header": "builtin_interfaces/Time stamp\nstring frame_id\n",
  "std_msgs/String": "string data\n",
  "tf2_msgs/TFMessage": "geometry_msgs/TransformStamped[] transforms\n",
};

/** The types `name` ("pkg/Type") uses, depth first, each once. */
function dependencies(name, seen = new Set()) {
  const pkg = name.split("/")[0];
  for (const line of DEFINITIONS[name].split("\n")) {
    const words = line.trim().split(/\s+/);
    if (words.length < 2 || words[0].startsWith("#") || line.includes("=")) continue;
    const base = words[0].replace(/\[.*\]$/, "");
    if (/^(bool|byte|char|int8|uint8|int16|uint16|int32|uint32|int64|uint64|float32|float64|string|wstring)$/.test(base)) continue;
    const full = base.includes("/") ? base : `${pkg}/${base}`;
    if (!(full in DEFINITIONS)) throw new Error(`${name}: no definition of ${full}`);
    if (!seen.has(full)) {
      seen.add(full);
      dependencies(full, seen);
    }
  }
  return seen;
}

/** The ros2msg schema text of `name` ("pkg/Type"). */
export function schemaText(name) {
  let text = DEFINITIONS[name];
  for (const dep of dependencies(name)) {
    const [pkg, type] = dep.split("/");
    text += `${"=".repeat(80)}\nMSG: ${pkg}/msg/${type}\n${DEFINITIONS[dep]}`;
  }
  return text;
}

/** The parsed definitions of `name` ("pkg/Type") for @foxglove/rosmsg2-serialization's
 * MessageReader and MessageWriter. The parser resolves field types by the MSG lines' names,
 * which the fields write without "/msg/" (as the .msg files do): parsed in that form, written
 * (schemaText) in the spec's. */
export function parsedDefinitions(name) {
  return parseDefinition(schemaText(name).replace(/^MSG: ([^/\s]+)\/msg\//gm, "MSG: $1/"), { ros2: true });
}
