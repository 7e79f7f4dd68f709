// Forward kinematics of a serial chain from its standard D-H rows (the seed's eq 3.1), exactly as
// common/kinematics does it: prev_T_this = Rot_z(theta) Trans_z(d) Trans_x(a) Rot_x(alpha), with
// theta = q[joint] + theta_offset on a joint row and theta = theta_offset on a fixed row.
// Pure functions, no three.js: the node test (tests/viewer/fk_test.mjs) checks them against
// teleop-kin fk. Matrices are 4x4 row-major arrays of 16 numbers; frame 0 is the base.

/** eq 3.1: the transform of one D-H row for joint angle theta [rad]. */
export function dhTransform(a, alpha, d, theta) {
  const ct = Math.cos(theta), st = Math.sin(theta);
  const ca = Math.cos(alpha), sa = Math.sin(alpha);
  return [
    ct, -st * ca, st * sa, a * ct,
    st, ct * ca, -ct * sa, a * st,
    0, sa, ca, d,
    0, 0, 0, 1,
  ];
}

/** a * b for 4x4 row-major matrices. */
export function multiply(a, b) {
  const out = new Array(16);
  for (let i = 0; i < 4; ++i) {
    for (let j = 0; j < 4; ++j) {
      let s = 0;
      for (let k = 0; k < 4; ++k) s += a[i * 4 + k] * b[k * 4 + j];
      out[i * 4 + j] = s;
    }
  }
  return out;
}

export const IDENTITY = [1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1];

/**
 * base_T_frame for every frame 0..rows (frame 0 = base, the last = EE).
 * @param dh rows as served by GET /robots: {a, alpha, d, theta_offset, joint} (joint -1: fixed)
 * @param q joint angles [rad], q[joint] for each joint row
 */
export function forwardKinematics(dh, q) {
  const frames = [IDENTITY];
  let base_T = IDENTITY;
  for (const row of dh) {
    const theta = row.theta_offset + (row.joint >= 0 ? q[row.joint] : 0);
    base_T = multiply(base_T, dhTransform(row.a, row.alpha, row.d, theta));
    frames.push(base_T);
  }
  return frames;
}

/** Origin [x, y, z] of a 4x4 row-major transform. */
export function originOf(t) {
  return [t[3], t[7], t[11]];
}

/** Rotation 3x3 (array of rows) of a 4x4 row-major transform. */
export function rotationOf(t) {
  return [[t[0], t[1], t[2]], [t[4], t[5], t[6]], [t[8], t[9], t[10]]];
}

/** EE pose like teleop-kin fk prints it: {position, rotation}. */
export function eePose(dh, q) {
  const frames = forwardKinematics(dh, q);
  const ee = frames[frames.length - 1];
  return { position: originOf(ee), rotation: rotationOf(ee) };
}
