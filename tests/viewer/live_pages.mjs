// The browser side of test_live.py: two pages on viewer A, one on viewer B. Every ~30 ms it
// writes page A1's state as one JSON line to OUT; once A1 has seen the slave engaged for a while
// it closes page A2 (a tab closed mid-run) and writes {"closed": ...}. Runs until SIGTERM.
// Usage: node live_pages.mjs URL_A URL_B OUT_JSONL
import { appendFileSync, writeFileSync } from 'node:fs';
import { launchBrowser, openPage, skipUnlessChromium, state, waitFor } from './viewer_harness.mjs';

const [urlA, urlB, out] = process.argv.slice(2);
skipUnlessChromium();
writeFileSync(out, '');
// Small pages: three software-rendered WebGL views share two cores with the system under test.
const browser = await launchBrowser({ width: 640, height: 400 });
let stopping = false;
process.on('SIGTERM', () => { stopping = true; });
const a1 = await openPage(browser, urlA);
const a2 = await openPage(browser, urlA);
const b1 = await openPage(browser, urlB);
// Attached and drawing (three.js set up, shaders compiled, frames arriving) before the run starts:
// software WebGL on a loaded machine takes a while the first time.
for (const p of [a1, a2, b1]) {
  await waitFor(p.page, () => window.teleopView.ready && window.teleopView.state().framesReceived > 0, undefined, 120000);
}
// The polled page in front: a background tab's page may answer only when throttling lets it.
await a1.page.bringToFront();
appendFileSync(out, JSON.stringify({ opened: 3 }) + '\n');
let engagedFrames = 0, closed = false;
while (!stopping) {
  const s = await state(a1.page).catch((e) => ({ error: String(e) }));
  appendFileSync(out, JSON.stringify({ a1: s }) + '\n');
  if (s.stations && s.stations.slave === 'engaged') ++engagedFrames;
  if (!closed && engagedFrames > 20) {
    await a2.page.close();
    closed = true;
    const b = await state(b1.page);
    appendFileSync(out, JSON.stringify({ closed: 'a2', b1: b }) + '\n');
  }
  await new Promise((r) => setTimeout(r, 30));
}
const b = await state(b1.page).catch(() => null);
appendFileSync(out, JSON.stringify({ end: true, b1: b, errors: [...a1.errors, ...a2.errors, ...b1.errors] }) + '\n');
await browser.close();
process.exit(0);
