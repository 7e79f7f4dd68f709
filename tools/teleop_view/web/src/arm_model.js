// One arm drawn from its D-H rows: a sphere at every frame origin, a cylinder from each frame
// origin to the next (a link), a short cylinder along the axis of every joint, and the EE axes.
// update() places them from base_T_frame of fk.js; nothing robot-specific here.
import * as THREE from 'three';

const UP = new THREE.Vector3(0, 1, 0);  // a three.js cylinder's axis

function placeBetween(mesh, a, b) {
  const dir = new THREE.Vector3().subVectors(b, a);
  const length = dir.length();
  mesh.visible = length > 1e-6;
  if (!mesh.visible) return;
  mesh.position.copy(a).addScaledVector(dir, 0.5);
  mesh.quaternion.setFromUnitVectors(UP, dir.divideScalar(length));
  mesh.scale.set(1, length, 1);
}

export class ArmModel {
  constructor(dh, color) {
    this.dh = dh;
    this.group = new THREE.Group();
    const link = new THREE.MeshStandardMaterial({ color, metalness: 0.2, roughness: 0.6 });
    const joint = new THREE.MeshStandardMaterial({ color: 0xdddddd, metalness: 0.1, roughness: 0.5 });
    const linkGeometry = new THREE.CylinderGeometry(0.03, 0.03, 1, 16);
    const jointGeometry = new THREE.CylinderGeometry(0.05, 0.05, 0.12, 20);
    const nodeGeometry = new THREE.SphereGeometry(0.035, 16, 8);
    this.links = dh.map(() => this.add(new THREE.Mesh(linkGeometry, link)));
    this.nodes = [...dh, null].map(() => this.add(new THREE.Mesh(nodeGeometry, link)));
    // Joint j turns about the z axis of the frame before its row.
    this.joints = dh.map((row, k) => (row.joint >= 0 ? { k, mesh: this.add(new THREE.Mesh(jointGeometry, joint)) } : null))
      .filter(Boolean);
    this.ee = new THREE.AxesHelper(0.15);
    this.ee.matrixAutoUpdate = false;
    this.group.add(this.ee);
  }

  add(mesh) {
    this.group.add(mesh);
    return mesh;
  }

  /** @param frames base_T_frame (4x4 row-major) for frames 0..n from forwardKinematics(). */
  update(frames) {
    const origin = (t) => new THREE.Vector3(t[3], t[7], t[11]);
    frames.forEach((t, k) => this.nodes[k].position.copy(origin(t)));
    for (let k = 0; k < this.links.length; ++k) placeBetween(this.links[k], origin(frames[k]), origin(frames[k + 1]));
    for (const { k, mesh } of this.joints) {
      const t = frames[k];
      const z = new THREE.Vector3(t[2], t[6], t[10]);
      mesh.position.copy(origin(t));
      mesh.quaternion.setFromUnitVectors(UP, z);
    }
    const ee = frames[frames.length - 1];
    this.ee.matrix.set(...ee);
    this.ee.matrixWorldNeedsUpdate = true;
  }
}
