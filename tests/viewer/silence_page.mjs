// The client side of test_silence.py: one browser page of a live teleop-view, whose state and
// silence banner are written every ~100 ms as one JSON line to OUT, until SIGTERM.
// Usage: node silence_page.mjs URL OUT_JSONL
import { appendFileSync, writeFileSync } from 'node:fs';
import { launchBrowser, openPage, skipUnlessChromium, state, waitFor } from './viewer_harness.mjs';

const [url, out] = process.argv.slice(2);
skipUnlessChromium();
writeFileSync(out, '');
let stopping = false;
process.on('SIGTERM', () => { stopping = true; });

const browser = await launchBrowser({ width: 480, height: 300 });
const page = await openPage(browser, url);
await waitFor(page.page, () => window.teleopView.ready && window.teleopView.state().framesReceived > 0, undefined, 120000);
appendFileSync(out, JSON.stringify({ opened: true }) + '\n');
while (!stopping) {
  const timeout = new Promise((_, reject) => setTimeout(() => reject(new Error('state() timed out')), 2000));
  const s = await Promise.race([state(page.page), timeout]).catch((e) => ({ error: String(e) }));
  const line = s.error ? s : {
    wall_ms: Date.now(), silence: s.silence, silent: s.silent, rejoins: s.rejoins, stations: s.stations,
    master_seq: s.master ? s.master.seq : null, slave_seq: s.slave ? s.slave.seq : null,
  };
  appendFileSync(out, JSON.stringify(line) + '\n');
  await new Promise((r) => setTimeout(r, 100));
}
appendFileSync(out, JSON.stringify({ end: true, errors: page.errors }) + '\n');
await browser.close();
process.exit(0);
