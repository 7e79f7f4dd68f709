// A path of EE positions as one line: either the whole run at once (replay: setAll, then
// showUntil(t) draws the part up to t) or appended point by point (live), in a fixed buffer.
import * as THREE from 'three';

const MAX_POINTS = 20000;

export class PathLine {
  constructor(color, parent, dashed = false) {
    this.positions = new Float32Array(MAX_POINTS * 3);
    this.times = [];
    this.count = 0;
    this.geometry = new THREE.BufferGeometry();
    this.geometry.setAttribute('position', new THREE.BufferAttribute(this.positions, 3));
    this.geometry.setDrawRange(0, 0);
    const material = dashed
      ? new THREE.LineDashedMaterial({ color, dashSize: 0.02, gapSize: 0.015 })
      : new THREE.LineBasicMaterial({ color });
    this.dashed = dashed;
    this.line = new THREE.Line(this.geometry, material);
    this.line.frustumCulled = false;
    parent.add(this.line);
  }

  /** rows: [t, x, y, z] sorted by t (longer runs are thinned to fit the buffer). */
  setAll(rows) {
    const step = Math.max(1, Math.ceil(rows.length / MAX_POINTS));
    this.count = 0;
    this.times = [];
    for (let i = 0; i < rows.length; i += step) this.put(rows[i][0], rows[i].slice(1));
    this.changed();
    this.geometry.setDrawRange(0, 0);
  }

  /** Draws the points with t <= t_s. */
  showUntil(t_s) {
    let lo = 0, hi = this.times.length;
    while (lo < hi) {
      const mid = (lo + hi) >> 1;
      if (this.times[mid] <= t_s) lo = mid + 1; else hi = mid;
    }
    this.geometry.setDrawRange(0, lo);
  }

  append(t, p) {
    if (this.count === MAX_POINTS) {  // full: keep the newer half
      const half = MAX_POINTS / 2;
      this.positions.copyWithin(0, half * 3);
      this.times = this.times.slice(half);
      this.count = half;
    }
    this.put(t, p);
    this.changed();
    this.geometry.setDrawRange(0, this.count);
  }

  put(t, p) {
    this.positions.set(p, this.count * 3);
    this.times.push(t);
    ++this.count;
  }

  changed() {
    this.geometry.attributes.position.needsUpdate = true;
    this.geometry.computeBoundingSphere();
    if (this.dashed) this.line.computeLineDistances();
  }
}
