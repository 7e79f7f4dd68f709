// The page's FK module (tools/teleop_view/web/src/fk.js) against teleop-kin fk: the same EE pose
// to 1e-9 on random configurations (within the joint limits) of both robots of the deployment.
// The D-H rows are the ones GET /robots serves (teleop-view --print-robots), as the page gets them;
// a robot's file there is relative to the deployment file's folder (no absolute path to the page).
// Usage: node fk_test.mjs TELEOP_VIEW TELEOP_KIN DEPLOYMENT [COUNT]
import { execFileSync } from 'node:child_process';
import { dirname, resolve } from 'node:path';
import { eePose } from '../../tools/teleop_view/web/src/fk.js';

const [viewExe, kinExe, deployment, countText] = process.argv.slice(2);
if (!viewExe || !kinExe || !deployment) {
  console.error('usage: node fk_test.mjs TELEOP_VIEW TELEOP_KIN DEPLOYMENT [COUNT]');
  process.exit(2);
}
const count = Number(countText || 60);
const TOLERANCE = 1e-9;

// A seeded generator (mulberry32): a failure reproduces.
let seed = 12345;
function random() {
  seed = (seed + 0x6d2b79f5) | 0;
  let t = seed;
  t = Math.imul(t ^ (t >>> 15), t | 1);
  t ^= t + Math.imul(t ^ (t >>> 7), t | 61);
  return ((t ^ (t >>> 14)) >>> 0) / 4294967296;
}

const scene = JSON.parse(execFileSync(viewExe, ['--config', deployment, '--print-robots'], { encoding: 'utf8' }));
let failures = 0, checked = 0, worst = 0;
for (const which of ['master', 'slave']) {
  const robot = scene[which];
  for (let i = 0; i < count; ++i) {
    const q = robot.limits.map(([lo, hi]) => lo + (hi - lo) * random());
    const page = eePose(robot.dh, q);
    const kin = JSON.parse(execFileSync(kinExe, ['fk', '--robot', resolve(dirname(deployment), robot.file), '--joints',
      q.map((v) => v.toPrecision(17)).join(',')], { encoding: 'utf8' }));
    let error = 0;
    for (let r = 0; r < 3; ++r) {
      error = Math.max(error, Math.abs(page.position[r] - kin.position[r]));
      for (let c = 0; c < 3; ++c) error = Math.max(error, Math.abs(page.rotation[r][c] - kin.rotation[r][c]));
    }
    worst = Math.max(worst, error);
    ++checked;
    if (!(error <= TOLERANCE)) {
      ++failures;
      console.error(`${which} q=[${q.join(', ')}]: page ${JSON.stringify(page)} vs teleop-kin ${JSON.stringify(kin)} (${error})`);
    }
  }
}
console.log(`${checked} configurations of ${scene.master.name} and ${scene.slave.name}: largest difference ${worst.toExponential(2)}, ` +
  `${failures} above ${TOLERANCE}`);
process.exit(failures === 0 && checked >= 100 ? 0 : 1);
