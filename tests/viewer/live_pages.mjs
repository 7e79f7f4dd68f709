// The client side of test_live.py. Viewer A: one browser page, whose state is written every
// ~30 ms as one JSON line to OUT. Viewer B: two plain WebSocket clients (what a page's socket
// is, without a renderer: one software-WebGL page is all two cores can draw next to the system
// under test); once page A has seen the slave engaged for a while, one of them is closed (a tab
// closed mid-run) and {"closed": ...} is written. Runs until SIGTERM.
// Usage: node live_pages.mjs URL_A URL_B OUT_JSONL
import { appendFileSync, writeFileSync } from 'node:fs';
import { createRequire } from 'node:module';
import { dirname, join } from 'node:path';
import { fileURLToPath } from 'node:url';
import { launchBrowser, openPage, skipUnlessChromium, state, waitFor } from './viewer_harness.mjs';

const require = createRequire(join(dirname(fileURLToPath(import.meta.url)), '..', '..', 'tools', 'teleop_view', 'web',
                                   'package.json'));
const WebSocket = require('ws');

const [urlA, urlB, out] = process.argv.slice(2);
skipUnlessChromium();
writeFileSync(out, '');
let stopping = false;
process.on('SIGTERM', () => { stopping = true; });

/** A WebSocket client of viewer B that counts the frames it receives. It sends the Origin of the
 *  viewer's own page, as the page's socket does (teleop-view refuses a WebSocket without it), and
 *  the URL's token, if any. */
function socketClient(url) {
  const client = { frames: 0, open: false, error: null };
  const page = new URL(url);
  const socketUrl = new URL(page.href);
  socketUrl.protocol = 'ws:';
  socketUrl.pathname = '/ws';
  client.ws = new WebSocket(socketUrl.href, { origin: page.origin });
  client.ws.on('open', () => { client.open = true; });
  client.ws.on('message', () => { ++client.frames; });
  client.ws.on('error', (e) => { client.error = String(e); });
  return client;
}
const b1 = socketClient(urlB);
const b2 = socketClient(urlB);

const browser = await launchBrowser({ width: 480, height: 300 });
const a1 = await openPage(browser, urlA);
// Attached and drawing (three.js set up, shaders compiled, frames arriving) before the run starts:
// software WebGL on a loaded machine takes a while the first time.
await waitFor(a1.page, () => window.teleopView.ready && window.teleopView.state().framesReceived > 0, undefined, 120000);
const deadline = Date.now() + 30000;
while (!(b1.frames > 0 && b2.frames > 0) && Date.now() < deadline) await new Promise((r) => setTimeout(r, 50));
appendFileSync(out, JSON.stringify({ opened: { pages: 1, sockets: [b1.frames, b2.frames] } }) + '\n');
let engagedFrames = 0, closed = false;
while (!stopping) {
  // Bounded: a page that does not answer in time is written as an error line, and polled again.
  const timeout = new Promise((_, reject) => setTimeout(() => reject(new Error('state() timed out')), 2000));
  const s = await Promise.race([state(a1.page), timeout]).catch((e) => ({ error: String(e) }));
  appendFileSync(out, JSON.stringify({ a1: s }) + '\n');
  if (s.stations && s.stations.slave === 'engaged') ++engagedFrames;
  if (!closed && engagedFrames > 20) {
    b2.ws.terminate();  // no close handshake: as a crashed or killed tab
    closed = true;
    appendFileSync(out, JSON.stringify({ closed: 'b2', b1_frames: b1.frames }) + '\n');
  }
  await new Promise((r) => setTimeout(r, 30));
}
appendFileSync(out, JSON.stringify({ end: true, b1: { framesReceived: b1.frames, error: b1.error },
                                     errors: a1.errors }) + '\n');
b1.ws.close();
await browser.close();
process.exit(0);
