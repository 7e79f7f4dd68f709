// teleop-view --replay of a committed force feedback recording (the wall scenario,
// tests/data/recordings/viewer_contact) in headless Chromium: at each time the page's forces are
// the recording's (slave_wrench.csv, master_force.csv: the newest row at or before it), an arrow
// stands at each arm's EE while its force is felt, as long as the force says, and none in free
// space; the panel gives both norms. A recording without force feedback draws no arrow
// (tests/data/recordings/viewer_short).
// Usage: node force_test.mjs TELEOP_VIEW CONTACT_RECORDING RECORDING_WITHOUT_FORCES
import { join } from 'node:path';
import {
  check, exitOnUnhandledRejection, exitWithChecks, launchBrowser, openReplay, readCsv, recordingClock, seekTo,
  skipUnlessChromium, stopViewer,
} from './viewer_harness.mjs';

const [exe, recording, without] = process.argv.slice(2);
if (!exe || !recording || !without) {
  console.error('usage: node force_test.mjs TELEOP_VIEW CONTACT_RECORDING RECORDING_WITHOUT_FORCES');
  process.exit(2);
}
skipUnlessChromium();
const failures = [];
const SLAVE_ARROW_M_PER_N = 0.001, MASTER_ARROW_M_PER_N = 0.01, FORCE_MIN_N = 0.05;  // main.js

const master = readCsv(join(recording, 'master_joint_state.csv'));
const slave = readCsv(join(recording, 'slave_joint_state.csv'));
const wrench = readCsv(join(recording, 'slave_wrench.csv'));
const force = readCsv(join(recording, 'master_force.csv'));
const { seconds, lastAt } = recordingClock(master, slave);
const vector = (r) => (r ? ['fx', 'fy', 'fz'].map((k) => Number(r[k])) : null);
const norm = (v) => Math.hypot(...v);

const browser = await launchBrowser();
exitOnUnhandledRejection();
try {
  const { viewer, page, errors } = await openReplay(browser, exe, recording);
  // The strongest contact, and a time in free space before the first one.
  const strongest = wrench.reduce((a, b) => (norm(vector(b)) > norm(vector(a)) ? b : a));
  const firstContact = wrench.find((r) => norm(vector(r)) > FORCE_MIN_N);
  check(norm(vector(strongest)) > 10, `the recording has a contact (${norm(vector(strongest)).toFixed(1)} N)`, failures);
  const times = [0.5 * seconds(firstContact), seconds(strongest), seconds(strongest) + 0.05];
  for (const t of times) {
    const s = await seekTo(page, t);
    for (const [side, rows, scale] of [['slave', wrench, SLAVE_ARROW_M_PER_N], ['master', force, MASTER_ARROW_M_PER_N]]) {
      const expected = vector(lastAt(rows, t));
      check(JSON.stringify(s.forces[side]) === JSON.stringify(expected),
        `t=${t.toFixed(3)} s: the ${side} force is the recording's (${JSON.stringify(expected)}; page ${JSON.stringify(s.forces[side])})`,
        failures);
      const felt = expected !== null && norm(expected) >= FORCE_MIN_N;
      const arrow = s.arrows[side];
      check(arrow.visible === felt && (!felt || Math.abs(arrow.length - Math.min(0.5, scale * norm(expected))) < 1e-9),
        `t=${t.toFixed(3)} s: the ${side} arrow ${felt ? `is drawn, ${(scale * norm(expected)).toFixed(3)} m` : 'is not drawn'} ` +
        `(page: ${JSON.stringify(arrow)})`, failures);
      if (felt) {
        const ee = s[side].ee;
        // The slave's arrow stands at its EE in the slave base frame (the scene's); the master's
        // in the master's group, at its EE in the WAM base frame.
        check(arrow.origin.every((x, i) => Math.abs(x - ee[i]) < 1e-9), `t=${t.toFixed(3)} s: at the ${side} EE`, failures);
      }
    }
  }
  const text = await page.evaluate(() => document.getElementById('streams').textContent);
  check(/force: slave contact [0-9.]+ N, operator [0-9.]+ N/.test(text), `the panel gives both forces ("${text}")`, failures);
  check(errors.length === 0, `no console errors (${JSON.stringify(errors)})`, failures);
  await stopViewer(viewer);

  // Without force feedback: no force, no arrow.
  const second = await openReplay(browser, exe, without);
  const s = await seekTo(second.page, 1.0);
  check(s.forces.slave === null && s.forces.master === null && !s.arrows.slave.visible && !s.arrows.master.visible,
    `a recording without force feedback: no force, no arrow (${JSON.stringify({ forces: s.forces, arrows: s.arrows })})`,
    failures);
  await stopViewer(second.viewer);
} finally {
  await browser.close();
}
exitWithChecks(failures);
