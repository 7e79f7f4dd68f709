// TF of a robot from its URDF, as ROS 2's robot_state_publisher computes it: every fixed joint
// once (/tf_static), every revolute joint per joint state (/tf): parent -> child is the joint's
// origin (xyz, rpy: R = Rz(yaw) Ry(pitch) Rx(roll)) followed by the rotation q about its axis.
// The URDF is teleop-kin's (tools/urdf): one description of each arm for the mirror and here.

/** Quaternion product a * b, each {x, y, z, w}. */
function multiply(a, b) {
  return {
    x: a.w * b.x + a.x * b.w + a.y * b.z - a.z * b.y,
    y: a.w * b.y - a.x * b.z + a.y * b.w + a.z * b.x,
    z: a.w * b.z + a.x * b.y - a.y * b.x + a.z * b.w,
    w: a.w * b.w - a.x * b.x - a.y * b.y - a.z * b.z,
  };
}

function axisAngle([ax, ay, az], angle) {
  const n = Math.hypot(ax, ay, az);
  const s = Math.sin(angle / 2) / n;
  return { x: ax * s, y: ay * s, z: az * s, w: Math.cos(angle / 2) };
}

function fromRpy([roll, pitch, yaw]) {
  return multiply(multiply(axisAngle([0, 0, 1], yaw), axisAngle([0, 1, 0], pitch)), axisAngle([1, 0, 0], roll));
}

function numbers(text, what) {
  const values = text.trim().split(/\s+/).map(Number);
  if (values.length !== 3 || values.some((v) => !Number.isFinite(v))) throw new Error(`URDF ${what}: "${text}"`);
  return values;
}

function attribute(tag, name) {
  const match = tag.match(new RegExp(`\\b${name}="([^"]*)"`));
  return match ? match[1] : undefined;
}

/** {robot, joints: [{name, type, parent, child, xyz, rotation, axis}]} of a URDF text. */
export function parseUrdf(text) {
  const robot = attribute(text.match(/<robot\b[^>]*>/)?.[0] ?? "", "name");
  if (!robot) throw new Error("URDF: no <robot name>");
  const joints = [];
  for (const [, open, body] of text.matchAll(/(<joint\b[^>]*>)([\s\S]*?)<\/joint>/g)) {
    const origin = body.match(/<origin\b[^>]*>/)?.[0] ?? "";
    const axis = body.match(/<axis\b[^>]*>/)?.[0];
    const joint = {
      name: attribute(open, "name"),
      type: attribute(open, "type"),
      parent: attribute(body.match(/<parent\b[^>]*>/)?.[0] ?? "", "link"),
      child: attribute(body.match(/<child\b[^>]*>/)?.[0] ?? "", "link"),
      xyz: numbers(attribute(origin, "xyz") ?? "0 0 0", "origin xyz"),
      rotation: fromRpy(numbers(attribute(origin, "rpy") ?? "0 0 0", "origin rpy")),
      axis: axis ? numbers(attribute(axis, "xyz"), "axis") : [1, 0, 0],
    };
    if (!joint.name || !joint.parent || !joint.child || !["fixed", "revolute"].includes(joint.type))
      throw new Error(`URDF joint ${joint.name ?? "?"}: needs a name, parent, child and type fixed or revolute`);
    joints.push(joint);
  }
  return { robot, joints };
}

function transform(joint, stamp, rotation) {
  const [x, y, z] = joint.xyz;
  return {
    header: { stamp, frame_id: joint.parent },
    child_frame_id: joint.child,
    transform: { translation: { x, y, z }, rotation },
  };
}

/** The fixed joints as TransformStamped messages. */
export function staticTransforms(urdf, stamp) {
  return urdf.joints.filter((j) => j.type === "fixed").map((j) => transform(j, stamp, j.rotation));
}

/** The revolute joints at `names`' positions `position` (a joint state) as TransformStamped. */
export function movingTransforms(urdf, names, position, stamp) {
  return urdf.joints
    .filter((j) => j.type === "revolute")
    .map((j) => {
      const index = names.indexOf(j.name);
      if (index < 0) throw new Error(`URDF joint ${j.name} is not in the joint state (${names.join(", ")})`);
      return transform(j, stamp, multiply(j.rotation, axisAngle(j.axis, position[index])));
    });
}

/** world -> base as a TransformStamped: rotation matrix r (3x3 rows), translation t. */
export function placement(base, r, t, stamp) {
  // Rotation matrix to quaternion (Shepperd's method: the largest of w, x, y, z first).
  const trace = r[0][0] + r[1][1] + r[2][2];
  let q;
  if (trace > 0) {
    const s = Math.sqrt(trace + 1) * 2;
    q = { w: s / 4, x: (r[2][1] - r[1][2]) / s, y: (r[0][2] - r[2][0]) / s, z: (r[1][0] - r[0][1]) / s };
  } else if (r[0][0] > r[1][1] && r[0][0] > r[2][2]) {
    const s = Math.sqrt(1 + r[0][0] - r[1][1] - r[2][2]) * 2;
    q = { w: (r[2][1] - r[1][2]) / s, x: s / 4, y: (r[0][1] + r[1][0]) / s, z: (r[0][2] + r[2][0]) / s };
  } else if (r[1][1] > r[2][2]) {
    const s = Math.sqrt(1 + r[1][1] - r[0][0] - r[2][2]) * 2;
    q = { w: (r[0][2] - r[2][0]) / s, x: (r[0][1] + r[1][0]) / s, y: s / 4, z: (r[1][2] + r[2][1]) / s };
  } else {
    const s = Math.sqrt(1 + r[2][2] - r[0][0] - r[1][1]) * 2;
    q = { w: (r[1][0] - r[0][1]) / s, x: (r[0][2] + r[2][0]) / s, y: (r[1][2] + r[2][1]) / s, z: s / 4 };
  }
  return {
    header: { stamp, frame_id: "world" },
    child_frame_id: base,
    transform: { translation: { x: t[0], y: t[1], z: t[2] }, rotation: { x: q.x, y: q.y, z: q.z, w: q.w } },
  };
}
