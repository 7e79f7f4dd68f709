// teleop-view --replay of a committed recording in headless Chromium: the page loads with no
// console errors, both arms are drawn (the canvas is not blank, its pixels change when the
// slider moves), the joint angles and station states the page reports at a time are the
// recording's, the page connects again to a teleop-view restarted on its port, and a malformed
// recording gives its message on the page and on stderr. Bound beyond 127.0.0.1 (127.0.0.2), the page opened with the printed URL (its token) works, one
// opened without the token gets nothing.
// Usage: node replay_test.mjs TELEOP_VIEW RECORDING MALFORMED_RECORDING SCREENSHOT_PNG
import { cpSync, mkdtempSync, readFileSync, rmSync, writeFileSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { join } from 'node:path';
import {
  canvasPixels, check, exitOnUnhandledRejection, exitWithChecks, launchBrowser, openPageUp, openReplay, PAGE_UP_MS, readCsv,
  recordingClock, seekTo, skipUnlessChromium, startViewer, state, stopViewer, until, waitFor,
} from './viewer_harness.mjs';

const [exe, recording, malformed, screenshot] = process.argv.slice(2);
if (!exe || !recording || !malformed || !screenshot) {
  console.error('usage: node replay_test.mjs TELEOP_VIEW RECORDING MALFORMED_RECORDING SCREENSHOT_PNG');
  process.exit(2);
}
skipUnlessChromium();
const failures = [];

// The recording as the test reads it (independently of the viewer).
const master = readCsv(join(recording, 'master_joint_state.csv'));
const slave = readCsv(join(recording, 'slave_joint_state.csv'));
const status = readCsv(join(recording, 'status.csv'));
const { lastAt } = recordingClock(master, slave);

const joints = (row) => Object.keys(row).filter((k) => /^q\d+$/.test(k)).sort((a, b) => a.slice(1) - b.slice(1))
  .map((k) => Number(row[k]));

// Fraction of the downsampled pixels that differ (any channel by more than 8).
function differing(a, b) {
  let n = 0;
  for (let i = 0; i < a.length; i += 4) {
    if (Math.abs(a[i] - b[i]) > 8 || Math.abs(a[i + 1] - b[i + 1]) > 8 || Math.abs(a[i + 2] - b[i + 2]) > 8) ++n;
  }
  return n / (a.length / 4);
}

const browser = await launchBrowser();
exitOnUnhandledRejection();
try {
  // --- a good recording
  const { viewer, page, errors } = await openReplay(browser, exe, recording);
  const first = await state(page);
  console.log(`page up [ms since navigation]: ${JSON.stringify(first.timing)}`);
  check(first.mode === 'replay' && first.playing === false, 'replay mode, started paused', failures);

  const duration = await page.evaluate(() => Number(document.getElementById('slider').max));
  check(duration > 1, `recording of ${duration.toFixed(2)} s`, failures);
  for (const t of [0.2 * duration, 0.5 * duration, 0.85 * duration]) {
    const s = await seekTo(page, t);
    const m = lastAt(master, t), sl = lastAt(slave, t);
    check(s.master && Number(m.seq) === s.master.seq && JSON.stringify(joints(m)) === JSON.stringify(s.master.q),
      `t=${t.toFixed(3)} s: master joints are the recording's (seq ${m.seq})`, failures);
    check(s.slave && Number(sl.seq) === s.slave.seq && JSON.stringify(joints(sl)) === JSON.stringify(s.slave.q),
      `t=${t.toFixed(3)} s: slave joints are the recording's (seq ${sl.seq})`, failures);
    const expected = {};
    for (const name of ['master', 'mapper', 'slave']) {
      const row = lastAt(status.filter((r) => r.station === name), t);
      if (row) expected[name] = row.state;
    }
    check(JSON.stringify(s.stations) === JSON.stringify(Object.fromEntries(Object.entries(expected).sort())) ||
          Object.entries(expected).every(([n, st]) => s.stations[n] === st),
      `t=${t.toFixed(3)} s: station states ${JSON.stringify(expected)} (page: ${JSON.stringify(s.stations)})`, failures);
    const panel = await page.evaluate(() => [...document.querySelectorAll('#stations tbody tr')]
      .map((tr) => [tr.dataset.station, tr.querySelector('.state').textContent]));
    check(Object.entries(expected).every(([n, st]) => panel.some(([pn, ps]) => pn === n && ps === st)),
      `t=${t.toFixed(3)} s: the status panel shows them (${JSON.stringify(panel)})`, failures);
  }

  // Pixels: not blank, and they change when the slider moves.
  await seekTo(page, 0.05 * duration);
  const early = await canvasPixels(page);
  const blank = early.map((v, i) => (i % 4 === 3 ? v : [0x1d, 0x20, 0x26][i % 4]));
  const drawn = differing(early, blank);
  check(drawn > 0.02, `canvas not blank (${(100 * drawn).toFixed(1)} % of pixels differ from the background)`, failures);
  await until(page, () => page.evaluate((v) => {
    const slider = document.getElementById('slider');
    slider.value = String(v);
    slider.dispatchEvent(new Event('input'));
  }, 0.95 * duration), () => Math.abs(window.teleopView.state().t - Number(document.getElementById('slider').value)) < 1e-6 &&
    window.teleopView.state().t > 0.9 * Number(document.getElementById('slider').max));
  const late = await canvasPixels(page);
  const moved = differing(early, late);
  check(moved > 0.002, `pixels change when the slider moves (${(100 * moved).toFixed(2)} % changed)`, failures);

  // The JVLC sphere of the scenario is on the page.
  const spheres = (await state(page)).spheres;
  check(spheres.length === 1 && spheres[0].kind === 'jvlc', `the scenario's JVLC sphere is drawn (${JSON.stringify(spheres)})`, failures);

  // Play runs the clock.
  await until(page, () => page.evaluate(() => { window.teleopView.seek(0); window.teleopView.play(); }),
    () => window.teleopView.state().playing === true && window.teleopView.state().t > 0.3);
  check(true, 'play advances the replay', failures);
  await page.evaluate(() => window.teleopView.pause());
  await seekTo(page, 0.6 * duration);
  await page.screenshot({ path: screenshot });
  console.log(`screenshot: ${screenshot}`);
  check(errors.length === 0, `no console errors (${JSON.stringify(errors)})`, failures);
  const code = await stopViewer(viewer);
  check(code === 0, `teleop-view stops on SIGINT with exit code 0 (${code})`, failures);

  // --- teleop-view restarted on the same port: the open page connects again by itself and replays
  await waitFor(page, () => !window.teleopView.state().connected);
  const said = await page.evaluate(() => document.getElementById('connection').textContent);
  check(/^disconnected .*trying again in/.test(said), `the page says it lost teleop-view (${JSON.stringify(said)})`,
    failures);
  const port = new URL(viewer.url).port;
  const again = await startViewer(exe, ['--replay', recording, '--paused', '--port', port]);
  await waitFor(page, () => window.teleopView.state().connected && window.teleopView.state().reconnects >= 1,
    undefined, PAGE_UP_MS);
  const resumed = await seekTo(page, 0.5 * duration);
  check(resumed.master !== null && resumed.reconnects >= 1,
    `the page reconnected to the restarted teleop-view (${resumed.reconnects}x) and replays`, failures);
  await page.close();
  check((await stopViewer(again)) === 0, 'the restarted teleop-view stops with exit code 0', failures);

  // --- a malformed recording: the message on the page and on stderr, the page still works
  const { viewer: bad, page: badPage } = await openReplay(browser, exe, malformed);
  const shown = await badPage.evaluate(() => {
    const box = document.getElementById('problems');
    return box.hidden ? '' : box.textContent;
  });
  const stderr = bad.stderr();
  const expectedLines = stderr.split('\n').filter((l) => l.startsWith('teleop-view: ')).map((l) => l.slice(13));
  console.log(`stderr of teleop-view:\n${stderr}`);
  check(/slave_joint_state\.csv line \d+: column 'q\d': expected a number/.test(stderr),
    'stderr names the file, line and what was expected (a number)', failures);
  check(/line \d+: expected \d+ fields/.test(stderr), 'stderr reports the truncated row with its line', failures);
  check(expectedLines.length > 0 && expectedLines.every((l) => shown.includes(l)),
    'the page shows every message of stderr', failures);
  const badState = await seekTo(badPage, 1.0);
  check(badState.master !== null && badState.slave !== null, 'the rest of the malformed recording still replays', failures);
  await badPage.close();
  check((await stopViewer(bad)) === 0, 'teleop-view did not crash on the malformed recording', failures);

  // --- a recording of an open deployment (status.csv says secured = 0): the page says UNSECURED;
  // the committed recording predates the column (unknown): no banner.
  check(first.unsecured.length === 0, `no UNSECURED banner without the column (${JSON.stringify(first.unsecured)})`,
    failures);
  const openCopy = mkdtempSync(join(tmpdir(), 'teleop_view_open_'));
  cpSync(recording, openCopy, { recursive: true });
  const statusLines = readFileSync(join(openCopy, 'status.csv'), 'utf8').split('\n');
  writeFileSync(join(openCopy, 'status.csv'),
    statusLines.map((l, i) => (l === '' ? l : i === 0 ? `${l},secured` : `${l},0`)).join('\n'));
  const { viewer: open, page: openPage_ } = await openReplay(browser, exe, openCopy);
  const openState = await seekTo(openPage_, 0.5 * duration);
  const banner = await openPage_.evaluate(() => document.getElementById('security').textContent);
  const stationNames = Object.keys(openState.stations).sort();
  check(stationNames.length > 0 && JSON.stringify(openState.unsecured) === JSON.stringify(stationNames) &&
        banner.startsWith('UNSECURED: '),
    `an open deployment's recording: the page says ${JSON.stringify(banner)} (stations ${JSON.stringify(stationNames)})`,
    failures);
  await openPage_.close();
  check((await stopViewer(open)) === 0, 'teleop-view stops after the open recording', failures);
  rmSync(openCopy, { recursive: true, force: true });

  // --- bound to 127.0.0.2: the token of the printed URL goes with every request of the page
  const bound = await startViewer(exe, ['--replay', recording, '--paused', '--bind', '127.0.0.2']);
  check(/^http:\/\/127\.0\.0\.2:\d+\/\?token=[0-9a-f]{32}$/.test(bound.url), `the URL carries a token (${bound.url})`,
    failures);
  const { page: tokenPage, errors: tokenErrors } = await openPageUp(browser, bound.url);
  const withToken = await seekTo(tokenPage, 1.0);
  check(withToken.master !== null && withToken.connected, 'the page with the token replays', failures);
  check(tokenErrors.length === 0, `no console errors with the token (${JSON.stringify(tokenErrors)})`, failures);
  await tokenPage.close();
  // A browser context of its own: without the cookie the first page got.
  const stranger = await browser.createBrowserContext();
  const bare = await stranger.newPage();
  const bareResponse = await bare.goto(bound.url.replace(/\?token=.*$/, ''), { waitUntil: 'load' });
  check(bareResponse.status() === 403, `without the token: HTTP ${bareResponse.status()}`, failures);
  await stranger.close();
  check((await stopViewer(bound)) === 0, 'teleop-view on 127.0.0.2 stops with exit code 0', failures);
} finally {
  await browser.close();
}
exitWithChecks(failures);
